// JSON the commands write (reports, patch networks): its folder made, written atomically.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace kao {

void write_json(const std::string& path, const nlohmann::json& j);

}  // namespace kao
