// `kao expression sheet`: the expressions gathered from files and folders, the face built once,
// the sheets written by inspection/expression_sheet.
#include "cli/expression_sheet_command.h"
#include "base/error.h"
#include "base/warnings.h"
#include "cli/built_face.h"
#include "inspection/expression_sheet.h"
#include "io/expression_file.h"
#include <cmath>
#include <filesystem>
#include <iostream>

namespace kao {

CLI::App* add_expression_sheet_command(CLI::App& expression, ExpressionRequest& r) {
    CLI::App* sheet = expression.add_subcommand(
        "sheet", "Render a contact sheet of a face posed by each expression of a library, beside its neutral");
    sheet->add_option("face", r.face_path, "The face file")->required();
    sheet->add_option("expressions", r.expression_paths,
                      "Expression files and library folders (each folder's *.json), tiled in this order")
        ->required();
    sheet->add_option("--weight", r.weight, "Every expression's weight (1: as authored)");
    sheet->add_option("--inspect", r.inspect_dir, "Write contact-sheet.png and contact-sheet-three-quarter.png here")
        ->required();
    return sheet;
}

namespace {

struct NamedExpression {
    std::string name;  // the file's name without ".json"
    Expression expression;
};

// The expressions of one argument: the file, or the folder's expression files by name.
std::vector<NamedExpression> expressions_of(const std::string& path) {
    namespace fs = std::filesystem;
    std::vector<std::string> warnings;
    std::vector<NamedExpression> found;
    if (fs::is_directory(path)) {
        for (auto& [name, e] : load_expression_folder(path, &warnings)) found.push_back({name, std::move(e)});
        if (found.empty()) throw InputError(path, "", "no expression files (*.json) in this folder");
    } else {
        if (!fs::is_regular_file(path)) throw InputError(path, "", "no expression file or library folder here");
        found.push_back({fs::path(path).stem().string(), load_expression_file(path, &warnings)});
    }
    for (const std::string& w : warnings) warn({path, "", w});
    return found;
}

}  // namespace

int expression_sheet_command(const ExpressionRequest& r) {
    if (!std::isfinite(r.weight)) throw InputError("", "--weight", "a finite number");
    std::vector<NamedExpression> library;
    for (const std::string& path : r.expression_paths)
        for (NamedExpression& e : expressions_of(path)) library.push_back(std::move(e));
    DecodedPhotos photos;  // the build's silhouettes, the tiles' photos
    const BuiltFace face = build_face(r.face_path, photos);
    std::vector<SheetExpression> tiles;
    for (const NamedExpression& e : library) tiles.push_back({e.name, &e.expression});
    const ExpressionSheetTimes t =
        write_expression_sheets(r.inspect_dir, face.instance, face.face().input, face.surface(), tiles, r.weight, photos);
    std::cout << face.face().description.path << ": " << t.tiles << " tiles at weight " << r.weight << " (posed builds "
              << t.build_seconds << " s, renders " << t.render_seconds << " s): contact-sheet.png and "
              << "contact-sheet-three-quarter.png in " << r.inspect_dir << std::endl;
    return 0;
}

}  // namespace kao
