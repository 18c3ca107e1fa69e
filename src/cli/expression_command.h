// `kao expression encode FACE.json POSED.json -o EXPR.json` and `kao expression apply FACE.json
// EXPR.json [--weight W] [--report R.json] [--inspect DIR]` [S5]: author model-independent
// deformation data on a face, and apply it to any face (the report's fields are a contract:
// face_width, per feature point `neutral` and `posed` [x, y, z], rebuild_seconds).
// `kao expression sheet` (cli/expression_sheet_command) is registered here with them.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace kao {

struct ExpressionRequest {
    std::string face_path, input_path, output_path;  // input: POSED.json (encode) or EXPR.json (apply)
    double weight = 1.0;
    std::string report_path, inspect_dir;
    std::vector<std::string> expression_paths;  // sheet: expression files and library folders, in order
};

// Adds `expression` with its `encode`, `apply` and `sheet` subcommands (ask each whether it parsed).
struct ExpressionCommands {
    CLI::App* encode = nullptr;
    CLI::App* apply = nullptr;
    CLI::App* sheet = nullptr;
};
ExpressionCommands add_expression_commands(CLI::App& app, ExpressionRequest& r);
int expression_encode_command(const ExpressionRequest& r);
int expression_apply_command(const ExpressionRequest& r);

}  // namespace kao
