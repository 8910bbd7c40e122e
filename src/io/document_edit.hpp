// io/document_edit.hpp — one key of a document set from outside the file.
//
// `labrador run --set KEY=VALUE` and every run of a study (studies/) change a
// scenario by editing its document tree (io/document.hpp) before the
// field-list reader sees it, so a changed value is checked exactly as if it
// had been written in the file, and errors are the reader's usual ones
// naming the key. KEY is a dotted path as the file would write it, with
// indices into arrays of tables from 0 ("environment.adhesion[1].mu0");
// tables on the way are created (a key no field names is then the usual
// unknown-key error), array items must exist. VALUE is a TOML value
// ("60 mph" in quotes, 0.05, false, [1]); text that is not one is taken as a
// string, so `--set environment.brake_demand.demand=emergency` works too.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "io/document.hpp"

namespace labrador::io {

struct Assignment {
  std::string key;  // dotted key path
  Node value;
};

// "KEY=VALUE" (as given to --set; `source` names it in errors). Throws InputError.
Assignment parse_assignment(std::string_view text, const std::string& source);

// Sets a.key to a.value in the table `root`. Throws InputError naming the key
// when the path runs through a value that is not a table or past an array's end.
void assign(Node& root, const Assignment& a);
void assign_all(Node& root, const std::vector<Assignment>& edits);

}  // namespace labrador::io
