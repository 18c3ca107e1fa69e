// `kao expression sheet FACE.json EXPRESSIONS... --inspect DIR [--weight W]`: the expression
// contact sheet (inspection/expression_sheet) of a face: the neutral face, then every expression
// file given and every *.json in each library folder given (by file name), in the order given;
// each tile is named by its file's name without ".json".
#pragma once
#include "cli/expression_command.h"
#include <CLI/CLI.hpp>

namespace kao {

// Adds `sheet` under `expression` (CLI11's app for it), filling `r`'s face, paths, weight and inspect folder.
CLI::App* add_expression_sheet_command(CLI::App& expression, ExpressionRequest& r);
int expression_sheet_command(const ExpressionRequest& r);

}  // namespace kao
