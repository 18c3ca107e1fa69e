// JSON output through batch's atomic writes.
#include "cli/json_output.h"
#include "base/error.h"
#include "batch/atomic_output.h"
#include <fstream>

namespace kao {

void write_json(const std::string& path, const nlohmann::json& j) {
    check_output_folder(path);
    write_atomically(path, [&](const std::string& temp) {
        std::ofstream out(temp);
        out << j.dump(1) << "\n";
        if (!out) throw RenderError(path + ": cannot write");
    });
}

}  // namespace kao
