// A file written whole or not at all: a temporary file beside it, renamed over it, so that a
// program stopped mid-write leaves the previous file (the pipeline cache, the first draws').
#pragma once
#include <cstddef>
#include <string>

namespace tp3 {

// Makes path's folder if needed; returns whether path now holds data (false: it is unchanged,
// the temporary file removed).
bool replaceFile(const std::string& path, const char* data, size_t size);

}  // namespace tp3
