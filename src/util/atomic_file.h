#pragma once
// Atomic writes: data goes to "<path>.tmp.<pid>", is flushed, then renamed over <path>,
// so a reader (or a crash) never sees a half-written file.
#include <string>
#include <string_view>

namespace pcmdm {

void write_file_atomic(const std::string& path, std::string_view bytes);
std::string read_file(const std::string& path);  // throws BadInput naming the path
bool file_exists(const std::string& path);
void make_directories(const std::string& path);  // mkdir -p; throws BadInput on failure

}  // namespace pcmdm
