// Atomic frame output: a frame is written to a temporary file in its final folder, flushed to
// disk, then renamed into place, so a reader never sees a half-written frame at its final path.
// The temporary file is `.NAME.tmp-HOST-PID` beside NAME: hidden, and named for its writer so a
// later batch on the same host can tell a dead writer's leftovers from a live one's.
#pragma once
#include <functional>
#include <string>

namespace kao {

// Calls `write(temp_path)`, fsyncs the result and renames it to `final_path`. The temporary file
// is removed if anything fails (and by a second stop signal, batch/stop_signals.h); the exception
// is passed on.
void write_atomically(const std::string& final_path, const std::function<void(const std::string&)>& write);

// Removes temporary files of `final_path` left by writers on this host that are no longer
// running (a batch killed with SIGKILL, a machine's crash); returns how many.
int remove_stale_temp_files(const std::string& final_path);

// Creates the folder that will hold `path` (and its parents) and makes sure a file can be created
// in it; InputError naming the folder and why if not (checked before a batch renders anything).
void check_output_folder(const std::string& path);

}  // namespace kao
