// `kao expression encode FACE.json POSED.json -o EXPR.json` and `kao expression apply FACE.json
// EXPR.json [--weight W] [--report R.json] [--inspect DIR]` [S5]: author model-independent
// deformation data on a face, and apply it to any face (the report's fields are a contract:
// face_width, per feature point `neutral` and `posed` [x, y, z], rebuild_seconds).
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace kao {

struct ExpressionRequest {
    std::string face_path, input_path, output_path;  // input: POSED.json (encode) or EXPR.json (apply)
    double weight = 1.0;
    std::string report_path, inspect_dir;
};

// Adds `expression` with its `encode` and `apply` subcommands (ask each whether it parsed).
struct ExpressionCommands {
    CLI::App* encode = nullptr;
    CLI::App* apply = nullptr;
};
ExpressionCommands add_expression_commands(CLI::App& app, ExpressionRequest& r);
int expression_encode_command(const ExpressionRequest& r);
int expression_apply_command(const ExpressionRequest& r);

}  // namespace kao
