// EditSession: a face file being set up in `kao edit` [S4.7]: its feature points as the page moves
// them, with undo and redo; after every change the file's text is read again by the face file's
// own reader (so a point outside its photo is the same error `kao build` gives, mapped to the
// landmark it names) and the face rebuilt (FacePreview); save writes the file atomically with only
// its points changed. No HTTP here: edit_server serves it, one request at a time.
#pragma once
#include "edit/face_preview.h"
#include "edit/head_refit.h"
#include "edit/view_ahead.h"
#include "edit/view_renderer.h"
#include "expression/expression.h"
#include "face/face_description.h"
#include "io/decoded_photos.h"
#include <nlohmann/json.hpp>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kao {

struct EditOptions {
    std::string expressions_dir;  // the library the view's expression slider poses with ("": none)
    int view_size = 320;          // the rendered view, pixels square
    bool head_model = true;       // false: S3.1's analytic profiles (faster; as --analytic-shape)
};

// One change to one point: placed where it was not, moved, or (undoing a placement) removed.
struct PointMove {
    bool front = true;
    std::string name;
    std::optional<Vec2d> before, after;
};

// A problem the page shows beside a point: the photo and landmark it names ("" when none).
struct PointProblem {
    std::string message;
    std::string photo;  // "front", "side" or ""
    std::string landmark;
};

class EditSession {
public:
    // Opens the face file at `path` (points may still be missing); InputError naming the file
    // when it cannot be read as a face file.
    explicit EditSession(const std::string& path, EditOptions options = {});

    // Writes a new face file at `path` for the two photos (paths relative to its folder when they
    // are beside it or below); InputError when the file exists or a photo cannot be read.
    static void create_face_file(const std::string& path, const std::string& front_image, const std::string& side_image);

    // Places or moves `name` on the front (`front`) or side photo to pixel `px` (rounded to a
    // hundredth). InputError for a landmark that is not entered on that photo. A point outside
    // its photo is taken, and reported by problems() until it is moved back.
    void move_point(bool front, const std::string& name, Vec2d px);
    bool undo();
    bool redo();
    // A move, undo or redo rebuilds at once with the fitted head kept (FacePreview). A refit fits
    // the head to the current points again (a second or two) in the background (HeadRefit):
    // start_refit starts one unless one is running or the head fits these points already, and
    // gives what to wait on (invalid when there is nothing to wait for; waiting needs no lock on
    // the session). take_refit takes a finished refit in: its preview when the points are still
    // the ones it fitted, else its head for the points as they are now; false when none is done.
    std::shared_future<void> start_refit();
    bool take_refit();
    bool refitting() const { return refit_ != nullptr; }
    // start_refit, its wait and take_refit in one.
    void refit_head();
    // Writes the file atomically; only the points change in its text.
    void save();
    bool dirty() const { return edited_text() != saved_text_; }

    // Everything the page draws: points, suggestions, outlines, the landmark table, the points
    // still to place, problems and warnings, undo/redo and save state, the expressions.
    nlohmann::json state() const;
    std::vector<PointProblem> problems() const;
    // The built face's view as PNG bytes; InputError while the face cannot be built. The view
    // asked for last is rendered again for every rebuild as soon as it is made (ViewAhead), so
    // a move's view is under way before the page asks for it.
    std::vector<unsigned char> view_png(const ViewRequest& view);
    // The photo's file, for the page to show.
    std::string photo_file(bool front) const { return front ? face_.photos.front.image : face_.photos.side.image; }
    const FaceDescription& face() const { return face_; }
    const FacePreview& preview() const { return *preview_; }
    // A number that changes with every rebuild (the page asks for the view again when it does).
    unsigned long generation() const { return generation_; }

private:
    std::string edited_text() const;
    void apply(const PointMove& m, bool forward);
    bool step(std::vector<PointMove>& from, std::vector<PointMove>& to, bool forward);
    void refresh(bool refit);
    void render_ahead();
    std::vector<unsigned char> render_png(const FacePreview& preview, const ViewRequest& view);

    std::string path_;
    EditOptions options_;
    std::string saved_text_;  // the file as it is on disk
    FacePhotos points_;       // the points being edited (only their `points` are used)
    FaceDescription face_;    // the last reading of the edited text that succeeded
    std::optional<PointProblem> read_problem_;  // the reader's error on the edited text
    std::vector<PointMove> undo_, redo_;
    DecodedPhotos photos_;
    std::map<std::string, Expression> library_;
    std::shared_ptr<const FacePreview> preview_;  // shared with the view rendered ahead
    std::unique_ptr<HeadRefit> refit_;  // after photos_: it reads them until it is done
    unsigned long generation_ = 0;
    std::optional<ViewRequest> last_view_;
    ViewRenderer views_;  // the textured views' tessellation work, kept from build to build
    ViewAhead ahead_;  // last: its render reads the preview, the photos, the library and views_
};

}  // namespace kao
