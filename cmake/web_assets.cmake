# The files of web/ that `labrador serve` embeds (server/web_assets.hpp), as
# paths relative to web/: everything the page ships, not its npm manifest,
# its dependencies or its tests, plus the two files of uPlot it loads.
# Shared by src/CMakeLists.txt (build dependencies) and embed_files.cmake.
set(labrador_uplot_files node_modules/uplot/dist/uPlot.esm.js node_modules/uplot/dist/uPlot.min.css)

function(labrador_web_files root out)
  set(files)
  file(GLOB entries LIST_DIRECTORIES true RELATIVE ${root} ${root}/*)
  foreach(e IN LISTS entries)
    if(e MATCHES "^(node_modules|tests|package\\.json|package-lock\\.json|\\..*)$")
      continue()
    endif()
    if(IS_DIRECTORY ${root}/${e})
      file(GLOB_RECURSE below RELATIVE ${root} ${root}/${e}/*)
      list(APPEND files ${below})
    else()
      list(APPEND files ${e})
    endif()
  endforeach()
  # uPlot comes from npm (web/package.json, installed by scripts/install-deps.sh).
  if(EXISTS ${root}/package.json)
    foreach(f IN LISTS labrador_uplot_files)
      list(APPEND files ${f})
    endforeach()
  endif()
  list(SORT files)
  set(${out} ${files} PARENT_SCOPE)
endfunction()
