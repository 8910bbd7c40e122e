// io/toml_implementation.cpp — toml++'s implementation, compiled once into
// labrador (src/CMakeLists.txt: linked statically for a fast start-up).
#define TOML_IMPLEMENTATION
#include <toml++/toml.h>
