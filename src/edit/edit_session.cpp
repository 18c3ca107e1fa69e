// EditSession: points, history, re-reading and saving of the face file being edited.
#include "edit/edit_session.h"
#include "base/error.h"
#include "batch/atomic_output.h"
#include "face/landmarks.h"
#include "io/expression_file.h"
#include "io/face_file.h"
#include "io/json_document.h"
#include "io/png_output.h"
#include <cmath>
#include <filesystem>
#include <fstream>

namespace kao {

namespace fs = std::filesystem;

namespace {

// The paper's attributes of a landmark by name [S2.1-S2.5].
nlohmann::json attribute_names(const Landmark& l) {
    nlohmann::json names = nlohmann::json::array();
    const std::pair<LandmarkAttribute, const char*> all[] = {
        {kBasicShape, "basic shape [S2.1]"}, {kEyeForming, "eye forming [S2.2]"}, {kMouthForming, "mouth forming [S2.3]"},
        {kMoving, "moving [S2.4]"},          {kFixing, "fixing [S2.5]"},          {kOutline, "outline"}};
    for (const auto& [a, name] : all)
        if (l.has(a)) names.push_back(name);
    return names;
}

nlohmann::json pixel(const Vec2d& p) { return {p.x, p.y}; }

nlohmann::json pixels(const std::map<std::string, Vec2d>& points) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [name, p] : points) out[name] = pixel(p);
    return out;
}

// The landmark and photo an error names: its JSON pointer /photos/<photo>/points/<name>, else the
// first landmark its message quotes (or starts with, as the fit's warnings do).
PointProblem problem_of(std::string message, const std::string& where, const std::string& file) {
    // Beside its point the message needs neither the file nor the pointer.
    for (const std::string& prefix : {file, where})
        if (!prefix.empty() && message.compare(0, prefix.size() + 2, prefix + ": ") == 0) message.erase(0, prefix.size() + 2);
    PointProblem p{message, "", ""};
    for (const char* photo : {"front", "side"}) {
        const std::string prefix = std::string("/photos/") + photo + "/points/";
        if (where.compare(0, prefix.size(), prefix) == 0) {
            p.photo = photo;
            p.landmark = where.substr(prefix.size(), where.find('/', prefix.size()) - prefix.size());
            return p;
        }
    }
    for (const Landmark& l : landmark_table())
        if (message.find("\"" + l.name + "\"") != std::string::npos || message.rfind(l.name + ":", 0) == 0) {
            p.landmark = l.name;
            return p;
        }
    return p;
}

double hundredth(double x) { return std::round(x * 100) / 100; }
double tenth(double x) { return std::round(x * 10) / 10; }

// A photo's path as the new face file writes it: relative to the file's folder when it is in it
// or below, else absolute (a path up through a folder not yet made cannot be opened).
std::string relative_image(const std::string& face_path, const std::string& image) {
    const fs::path folder = fs::absolute(face_path).parent_path().lexically_normal();
    const fs::path photo = fs::absolute(image).lexically_normal();
    const fs::path rel = photo.lexically_relative(folder);
    return rel.empty() || *rel.begin() == ".." ? photo.generic_string() : rel.generic_string();
}

// The face file written atomically (batch/atomic_output: a reader never sees half a file).
void write_face_text(const std::string& path, const std::string& text) {
    write_atomically(path, [&](const std::string& temp) {
        std::ofstream out(temp, std::ios::binary);
        out << text;
        if (!out.flush()) throw InputError(path, "", "cannot write the face file");
    });
}

}  // namespace

EditSession::EditSession(const std::string& path, EditOptions options) : path_(path), options_(std::move(options)) {
    saved_text_ = read_text_file(path, "face file");
    face_ = read_face_file(saved_text_, path_, FacePoints::AsPlaced);
    points_ = face_.photos;
    if (!options_.expressions_dir.empty()) library_ = load_expression_folder(options_.expressions_dir);
    refresh(true);
}

void EditSession::create_face_file(const std::string& path, const std::string& front_image, const std::string& side_image) {
    if (fs::exists(path)) throw InputError(path, "", "exists already: --front and --side only create a new face file");
    const std::string text = new_face_file_text(fs::path(path).stem().string(), relative_image(path, front_image),
                                                relative_image(path, side_image));
    read_face_file(text, path, FacePoints::AsPlaced);  // both photos readable
    if (!fs::path(path).parent_path().empty()) fs::create_directories(fs::path(path).parent_path());
    write_face_text(path, text);
}

std::string EditSession::edited_text() const { return face_file_with_points(saved_text_, points_); }

void EditSession::move_point(bool front, const std::string& name, Vec2d px) {
    const auto l = find_landmark(name);
    if (!l || !entered_on(*l, front, points_.shows))
        throw InputError("move", name, std::string("no landmark \"") + name + "\" is entered on the " + (front ? "front" : "side") + " photo");
    FacePhoto& photo = front ? points_.front : points_.side;
    PointMove m{front, name, std::nullopt, Vec2d(hundredth(px.x), hundredth(px.y))};
    const auto at = photo.points.find(name);
    if (at != photo.points.end()) m.before = at->second;
    apply(m, true);
    undo_.push_back(m);
    redo_.clear();
    refresh(false);
}

void EditSession::apply(const PointMove& m, bool forward) {
    auto& points = (m.front ? points_.front : points_.side).points;
    const std::optional<Vec2d>& to = forward ? m.after : m.before;
    if (to) points[m.name] = *to;
    else points.erase(m.name);
}

// One step through the history: the last move of `from` applied (forward) or taken back, and
// kept on `to`.
bool EditSession::step(std::vector<PointMove>& from, std::vector<PointMove>& to, bool forward) {
    if (from.empty()) return false;
    apply(from.back(), forward);
    to.push_back(from.back());
    from.pop_back();
    refresh(false);
    return true;
}

bool EditSession::undo() { return step(undo_, redo_, false); }

bool EditSession::redo() { return step(redo_, undo_, true); }

void EditSession::save() {
    const std::string text = edited_text();
    write_face_text(path_, text);
    saved_text_ = text;
}

std::shared_future<void> EditSession::start_refit() {
    if (refit_) return refit_->done();
    // Nothing to fit: no head model, a text the reader refuses, points still to place (each
    // move fits the head then), or the head fitted to these points already.
    if (!options_.head_model || read_problem_ || !all_points_placed(face_) || preview_->head_fitted()) return {};
    refit_ = std::make_unique<HeadRefit>(face_, photos_);
    return refit_->done();
}

bool EditSession::take_refit() {
    if (!refit_ || !refit_->ready()) return false;
    std::unique_ptr<FacePreview> fitted = refit_->take();
    const bool same_points = refit_->face().photos.front.points == face_.photos.front.points &&
                             refit_->face().photos.side.points == face_.photos.side.points;
    refit_.reset();
    if (same_points) preview_ = std::move(fitted);
    else if (fitted->built()) preview_ = std::make_shared<const FacePreview>(face_, photos_, options_.head_model, fitted.get());
    else return false;  // a fit of points since moved failed: the head kept until the next refit
    ++generation_;
    render_ahead();
    return true;
}

void EditSession::refit_head() {
    const std::shared_future<void> done = start_refit();
    if (!done.valid()) return;
    done.wait();
    take_refit();
}

// The edited text read as `kao build` reads a file (a problem keeps the last good reading), then
// the face rebuilt from it, with the head fitted again (`refit`) or kept.
void EditSession::refresh(bool refit) {
    try {
        face_ = read_face_file(edited_text(), path_, FacePoints::AsPlaced);
        read_problem_.reset();
    } catch (const InputError& e) {
        read_problem_ = problem_of(e.what(), e.where(), e.file());
    }
    if (!read_problem_ || !preview_)
        preview_ = std::make_shared<const FacePreview>(face_, photos_, options_.head_model, refit ? nullptr : preview_.get());
    ++generation_;
    render_ahead();
}

// The page's last view of the new build, started now (a face that cannot be built has none).
void EditSession::render_ahead() {
    if (!last_view_ || read_problem_ || !preview_->built()) return;
    ahead_.start(generation_, *last_view_,
                 [this, preview = preview_, view = *last_view_] { return render_png(*preview, view); });
}

std::vector<PointProblem> EditSession::problems() const {
    std::vector<PointProblem> out;
    if (read_problem_) out.push_back(*read_problem_);
    else if (preview_->error()) out.push_back(problem_of(preview_->error()->first, preview_->error()->second, path_));
    return out;
}

nlohmann::json EditSession::state() const {
    nlohmann::json s;
    s["file"] = path_;
    s["name"] = face_.name;
    s["dirty"] = dirty();
    s["can_undo"] = !undo_.empty();
    s["can_redo"] = !redo_.empty();
    s["generation"] = generation_;
    s["built"] = preview_->built() && !read_problem_;
    s["build_seconds"] = preview_->seconds();
    s["build_stage_seconds"] = preview_->stage_seconds();
    s["head_fitted"] = preview_->head_fitted();
    s["refitting"] = refitting();
    nlohmann::json to_place = nlohmann::json::array(), landmarks = nlohmann::json::array();
    for (const Landmark& l : landmark_table()) {
        const bool on_front = entered_on(l, true, points_.shows), on_side = entered_on(l, false, points_.shows);
        if (!on_front && !on_side) continue;
        landmarks.push_back({{"name", l.name}, {"description", l.description}, {"attributes", attribute_names(l)},
                             {"front", on_front}, {"side", on_side}});
        for (bool front : {true, false})
            if ((front ? on_front : on_side) && !(front ? points_.front : points_.side).points.count(l.name))
                to_place.push_back({{"name", l.name}, {"photo", front ? "front" : "side"}});
    }
    s["landmarks"] = landmarks;
    s["to_place"] = to_place;
    for (bool front : {true, false}) {
        const FacePhoto& p = front ? points_.front : points_.side;
        const FacePhoto& read = front ? face_.photos.front : face_.photos.side;
        nlohmann::json outline = nlohmann::json::array();
        for (const PhotoSegment& seg : preview_->outline(front))  // a tenth of a pixel: the page draws no finer
            outline.push_back({tenth(seg.a.x), tenth(seg.a.y), tenth(seg.b.x), tenth(seg.b.y)});
        s["photos"][front ? "front" : "side"] = {{"width", read.width},         {"height", read.height},
                                                  {"points", pixels(p.points)}, {"predicted", pixels(preview_->predicted(front))},
                                                  {"outline", outline}};
    }
    s["photos"]["side"]["shows"] = points_.shows == ShownSide::Right ? "right" : "left";
    nlohmann::json problems = nlohmann::json::array();
    for (const PointProblem& p : this->problems())
        problems.push_back({{"message", p.message}, {"photo", p.photo}, {"landmark", p.landmark}});
    s["problems"] = problems;
    s["warnings"] = preview_->warnings();
    nlohmann::json expressions = nlohmann::json::array();
    for (const auto& [name, e] : library_) expressions.push_back(name);
    s["expressions"] = expressions;
    return s;
}

std::vector<unsigned char> EditSession::view_png(const ViewRequest& view) {
    last_view_ = view;
    if (std::optional<std::vector<unsigned char>> ahead = ahead_.take(generation_, view)) return std::move(*ahead);
    return render_png(*preview_, view);
}

// On the session's thread or ViewAhead's: reads only what no request changes (the preview
// given, the library, the photos' cache and the views' renderer, which lock themselves).
std::vector<unsigned char> EditSession::render_png(const FacePreview& preview, const ViewRequest& view) {
    return png_bytes(preview.render(view, options_.view_size, library_, photos_, &views_));
}

}  // namespace kao
