// Atomic frame output: a frame is written to a temporary file in its final folder, flushed to
// disk, then renamed into place, so a reader never sees a half-written frame at its final path.
#pragma once
#include <functional>
#include <string>

namespace kao {

// Calls `write(temp_path)`, fsyncs the result and renames it to `final_path`. The temporary file
// is removed if anything fails; the exception is passed on.
void write_atomically(const std::string& final_path, const std::function<void(const std::string&)>& write);

// Creates the folder that will hold `path` (and its parents); RenderError naming it if it cannot.
void make_parent_folder(const std::string& path);

}  // namespace kao
