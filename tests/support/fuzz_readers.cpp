// kao's readers as the fuzzer and its regression test call them (tests/support/fuzz_readers.h).
#include "support/fuzz_readers.h"
#include "base/error.h"
#include "io/capture_take_file.h"
#include "io/chan_file.h"
#include "io/decoded_photos.h"
#include "face/photo_reconstruction.h"
#include "io/expression_file.h"
#include "io/exr_frame_check.h"
#include "io/face_file.h"
#include "io/gltf_camera.h"
#include "io/gltf_mesh.h"
#include "io/gltf_take.h"
#include "io/image_input.h"
#include "io/shot_file.h"
#include <algorithm>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace kao::fuzz {
namespace {

// Real folders, linked files: a reader that resolves "../faces/lee/front.png" from the copy finds
// the file, and no input written into the copy lands in the repository.
void mirror(const fs::path& from, const fs::path& to) {
    fs::create_directories(to);
    for (const fs::directory_entry& e : fs::directory_iterator(from)) {
        const fs::path target = to / e.path().filename();
        if (e.is_directory())
            mirror(e.path(), target);
        else
            fs::create_symlink(fs::absolute(e.path()), target);
    }
}

std::string scratch_root;

void remove_scratch() {
    std::error_code ignored;
    if (!scratch_root.empty()) fs::remove_all(scratch_root, ignored);
}

bool starts_with(const uint8_t* data, size_t size, const std::string& magic) {
    return size >= magic.size() && std::equal(magic.begin(), magic.end(), reinterpret_cast<const char*>(data));
}

// A named file, whatever the bytes.
std::function<std::string(const uint8_t*, size_t)> named(const std::string& name) {
    return [name](const uint8_t*, size_t) { return name; };
}

// ".glb" for binary glTF (magic "glTF"), else ".gltf": the reader picks its parser by extension.
std::function<std::string(const uint8_t*, size_t)> gltf_named(const std::string& stem) {
    return [stem](const uint8_t* data, size_t size) { return stem + (starts_with(data, size, "glTF") ? ".glb" : ".gltf"); };
}

// The extension a file of these bytes would have, by its magic number (PNG when none is known).
std::string image_name(const uint8_t* data, size_t size) {
    if (starts_with(data, size, "\xff\xd8")) return "fuzz-image.jpg";
    if (starts_with(data, size, std::string("\x76\x2f\x31\x01", 4))) return "fuzz-image.exr";
    if (starts_with(data, size, "#?")) return "fuzz-image.hdr";
    if (starts_with(data, size, "II*") || starts_with(data, size, "MM")) return "fuzz-image.tif";
    return "fuzz-image.png";
}

DecodedPhotos& photos() {
    static DecodedPhotos decoded;  // the demo face's photos, decoded once for every input
    return decoded;
}

// The resume check's idea of the demo shot's frame: 960 x 540, RGBA and Z.
const ExpectedFrame& demo_frame() {
    static const ExpectedFrame expected = [] {
        Format format;
        format.width = 960;
        format.height = 540;
        return expected_frame(format, AovSelection{});
    }();
    return expected;
}

std::vector<FuzzReader> make_readers() {
    std::vector<FuzzReader> r;
    // A shot: the whole reader (format, frames, render, camera, lights, props, faces and their
    // animation and takes), from scenes/demo so the demo's relative paths resolve. A shot with a
    // face builds it (the head fit: 40 s under the sanitizers), so the seeds have none.
    r.push_back({"shot", "demo", named("fuzz-shot.json"), [](const std::string& p) { load_shot(p, photos()); }});
    // A face file: read and its points reconstructed [S4.3]. The head fit after it (what a shot's
    // face gets, load_face_instance) is a solve, not a reader: 40 s an input under the sanitizers.
    r.push_back({"face", "faces/lee", named("fuzz-face.json"), [](const std::string& p) {
                     const FaceDescription face = load_face_file(p);
                     reconstruct_points(face.photos, p);
                 }});
    // An expression: control rows, dense motion, or a mix of other files of its folder.
    r.push_back({"expression", "expressions", named("fuzz-expression.json"),
                 [](const std::string& p) { load_expression_file(p); }});
    // A match-move camera's .chan lines.
    r.push_back({"chan", "", named("fuzz-camera.chan"), [](const std::string& p) { load_chan_file(p); }});
    // A glTF or GLB prop: meshes under the node hierarchy, materials, embedded images.
    r.push_back({"gltf_prop", "", gltf_named("fuzz-prop"), [](const std::string& p) {
                     GltfOptions options;
                     options.materials = true;
                     load_gltf_mesh(p, options);
                 }});
    // A glTF or GLB match-move camera: node chain, lens, animation.
    r.push_back({"gltf_camera", "", gltf_named("fuzz-camera"),
                 [](const std::string& p) { load_gltf_camera(GltfCameraRequest{p, "", ""}); }});
    // A Live Link Face take (CSV) at 25 fps.
    r.push_back({"take_csv", "", named("fuzz-take.csv"),
                 [](const std::string& p) { load_capture_take_csv(p, FrameRate{25, 1}); }});
    // A glTF take: an animation of a mesh's ARKit-named morph-target weights.
    r.push_back({"take_gltf", "", gltf_named("fuzz-take"),
                 [](const std::string& p) { load_gltf_take(p, GltfTakeChoice{}); }});
    // A photo, environment map or texture through the image input (OpenImageIO, then OpenColorIO).
    r.push_back({"image", "", image_name, [](const std::string& p) { load_image(p, "sRGB"); }});
    // The resume check on an EXR already in the output folder: finished frame, or damaged?
    r.push_back({"exr_check", "", named("fuzz-frame.exr"), [](const std::string& p) {
                     const FrameCheck c = check_exr_frame(p, demo_frame());
                     if (!c.complete && c.problem.empty()) throw RenderError("an incomplete frame without a reason");
                 }});
    return r;
}

}  // namespace

const std::vector<FuzzReader>& fuzz_readers() {
    static const std::vector<FuzzReader> readers = make_readers();
    return readers;
}

const FuzzReader* find_fuzz_reader(const std::string& name) {
    for (const FuzzReader& r : fuzz_readers())
        if (r.name == name) return &r;
    return nullptr;
}

const std::string& scratch_scenes() {
    static const std::string scenes = [] {
        const fs::path root = fs::temp_directory_path() / ("kao-fuzz-" + std::to_string(getpid()));
        fs::remove_all(root);
        mirror(fs::path(KAO_SOURCE_DIR) / "scenes", root / "scenes");
        // The hand-made seeds, where the seed shots name them ("../fuzz/gltf/camera.glb").
        mirror(fs::path(KAO_SOURCE_DIR) / "tests" / "fuzz" / "seeds", root / "scenes" / "fuzz");
        scratch_root = root.string();
        std::atexit(remove_scratch);
        return (root / "scenes").string();
    }();
    return scenes;
}

ReadResult read_input(const FuzzReader& reader, const uint8_t* data, size_t size) {
    const fs::path dir = reader.folder.empty() ? fs::path(scratch_scenes()) : fs::path(scratch_scenes()) / reader.folder;
    const std::string path = (dir / reader.file_name(data, size)).string();
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
        if (!out) return {ReadOutcome::Failed, "cannot write the input to " + path};
    }
    ReadResult result;
    try {
        reader.read(path);
    } catch (const InputError& e) {
        result = {ReadOutcome::Refused, e.what()};
    } catch (const std::exception& e) {
        result = {ReadOutcome::Failed, e.what()};
    } catch (...) {
        result = {ReadOutcome::Failed, "a non-exception was thrown"};
    }
    std::error_code ignored;
    fs::remove(path, ignored);
    return result;
}

}  // namespace kao::fuzz
