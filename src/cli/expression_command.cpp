// `kao expression`: encode against the authoring face's neutral build; apply on any face's.
#include "cli/expression_command.h"
#include "cli/expression_sheet_command.h"
#include "base/error.h"
#include "base/stopwatch.h"
#include "base/warnings.h"
#include "cli/built_face.h"
#include "cli/json_output.h"
#include "expression/expression.h"
#include "io/expression_file.h"
#include "inspection/face_inspection.h"
#include <nlohmann/json.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>

namespace kao {

ExpressionCommands add_expression_commands(CLI::App& app, ExpressionRequest& r) {
    CLI::App* expr = app.add_subcommand("expression", "Author and apply expressions (model-independent deformation data)");
    expr->require_subcommand(1);
    ExpressionCommands c;
    c.encode = expr->add_subcommand("encode", "Encode target positions of moving feature points as an expression");
    c.encode->add_option("face", r.face_path, "The authoring face's face file")->required();
    c.encode->add_option("posed", r.input_path, "Posed targets (JSON: points [x, y, z] in the face's frame, angles)")->required();
    c.encode->add_option("-o,--out", r.output_path, "The expression file to write")->required();
    c.apply = expr->add_subcommand("apply", "Apply an expression to a face and rebuild it");
    c.apply->add_option("face", r.face_path, "The face file")->required();
    c.apply->add_option("expression", r.input_path, "The expression file")->required();
    c.apply->add_option("--weight", r.weight, "The expression's weight (1: as authored)");
    c.apply->add_option("--report", r.report_path, "Write the neutral and posed feature points (JSON) here");
    c.apply->add_option("--inspect", r.inspect_dir, "Write the posed face rendered front and three-quarter here");
    c.sheet = add_expression_sheet_command(*expr, r);
    return c;
}

namespace {

void print_warnings(const std::string& path, const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings) warn({path, "", w});
}

nlohmann::json vec(const Vec3d& v) { return {v.x, v.y, v.z}; }

}  // namespace

int expression_encode_command(const ExpressionRequest& r) {
    std::vector<std::string> warnings;
    const PosedTargets posed = load_posed_file(r.input_path, &warnings);
    print_warnings(r.input_path, warnings);
    DecodedPhotos photos;
    const BuiltFace face = build_face(r.face_path, photos);
    const std::string name = posed.name.empty() ? std::filesystem::path(r.output_path).stem().string() : posed.name;
    const Expression e = encode_expression(name, face.surface(), posed.points, posed.pose, posed.controls);
    write_json(r.output_path, expression_json(e));
    std::cout << r.output_path << ": expression \"" << e.name << "\", " << e.points.size() << " moving points, "
              << e.controls.size() << " control points" << std::endl;
    return 0;
}

int expression_apply_command(const ExpressionRequest& r) {
    if (!std::isfinite(r.weight)) throw InputError("", "--weight", "a finite number");
    std::vector<std::string> warnings;
    const Expression e = load_expression_file(r.input_path, &warnings);
    print_warnings(r.input_path, warnings);
    DecodedPhotos photos;  // the build's silhouettes, the renders' photos
    const BuiltFace face = build_face(r.face_path, photos);
    const Stopwatch clock;
    const FaceSurface posed = build_face_surface(posed_input(face.face().input, face.surface(), {{&e, r.weight}}));
    const double seconds = clock.seconds();
    std::cout << face.face().description.path << ": " << e.name << " at weight " << r.weight << ", rebuilt in " << seconds << " s" << std::endl;
    if (!r.report_path.empty()) {
        nlohmann::json points = nlohmann::json::object();
        for (size_t k = 0; k < posed.fits.size(); ++k)
            points[posed.fits[k].name] = {{"neutral", vec(face.surface().landmark_point(posed.fits[k].name))},
                                          {"posed", vec(posed.landmark_point(posed.fits[k].name))},
                                          {"solved", vec(posed.fits[k].on_surface)}};
        const nlohmann::json report = {{"face", face.face().description.path}, {"expression", e.name}, {"weight", r.weight},
                                       {"face_width", face.surface().face_width}, {"rebuild_seconds", seconds},
                                       {"eye_interference_samples", posed.eyes[0].interference_samples +
                                                                        posed.eyes[1].interference_samples +
                                                                        posed.eye_interference_samples},
                                       {"points", points}};
        write_json(r.report_path, report);
    }
    if (!r.inspect_dir.empty()) {
        write_face_renders(r.inspect_dir, face.instance, posed, photos);
        std::cout << "posed face renders in " << r.inspect_dir << std::endl;
    }
    return 0;
}

}  // namespace kao
