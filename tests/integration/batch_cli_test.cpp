// Overnight batches through the kao binary [issue 6]: --resume after a kill -9 and after a
// truncated frame, SIGTERM, bad output folders, a full disk, broken photos, threads from the
// farm and the CPU set, warnings as log events (determinism: determinism_test.cpp).
#include "io/exr_frame_check.h"
#include "support/run_tool.h"
#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>
#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>
#include <unistd.h>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

namespace {

namespace fs = std::filesystem;
using kao::test::ToolRun;

ToolRun run_kao(const std::string& args, const fs::path& dir) { return kao::test::run_tool(KAO_BINARY, args, dir); }

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A bicubic square under a moving camera: cheap frames that still differ from each other.
std::string square_shot(const fs::path& out, int width, int samples) {
    std::ostringstream s;
    s << R"({"kao_shot": 1, "format": {"width": )" << width << R"(, "height": )" << width * 3 / 4
      << R"(}, "fps": 25, "frames": [1, 400], "output": ")" << out.string() << R"(", "render": {"samples": )" << samples
      << R"(}, "surfaces": [{"degree": 3, "patches": [[)";
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            s << (i || j ? "," : "") << "[" << (-0.5 + i / 3.0) << "," << (-0.5 + j / 3.0) << "," << 0.2 * (i % 2) << "]";
    s << R"(]]}], "camera": {"keys": [{"frame": 1, "position": [0, 0, 4], "look_at": [0, 0, 0], "focal_mm": 50},)"
      << R"({"frame": 400, "position": [2, 1, 3], "look_at": [0, 0, 0], "focal_mm": 50}]}})";
    return s.str();
}

// The demo face shot with its paths made absolute, writing to `out`; `face` replaces its face file.
std::string face_shot(const fs::path& out, const std::string& face = "") {
    const fs::path demo = fs::path(KAO_SOURCE_DIR) / "scenes/demo";
    nlohmann::json shot = nlohmann::json::parse(std::ifstream(demo / "face.json"));
    shot["output"] = out.string();
    for (auto& f : shot["faces"]) {
        f["face"] = face.empty() ? fs::weakly_canonical(demo / f["face"].get<std::string>()).string() : face;
        f["expressions"] = fs::weakly_canonical(demo / f["expressions"].get<std::string>()).string();
    }
    for (auto& l : shot["lights"])
        if (l.contains("image")) l["image"] = fs::weakly_canonical(demo / l["image"].get<std::string>()).string();
    return shot.dump(1);
}

std::string frame_path(const fs::path& folder, int frame) {
    char name[32];
    std::snprintf(name, sizeof name, "f.%04d.exr", frame);
    return (folder / name).string();
}

kao::ExpectedFrame expected(int width) {
    kao::Format f;
    f.width = width;
    f.height = width * 3 / 4;
    return kao::expected_frame(f, kao::AovSelection{});
}

// Frames that are at their final paths, each checked complete.
std::map<int, fs::file_time_type> complete_frames(const fs::path& folder, int width) {
    std::map<int, fs::file_time_type> frames;
    static const std::regex name(R"(f\.([0-9]{4})\.exr)");
    for (const auto& e : fs::directory_iterator(folder)) {
        std::smatch m;
        const std::string n = e.path().filename().string();
        if (!std::regex_match(n, m, name)) continue;
        const kao::FrameCheck check = kao::check_exr_frame(e.path().string(), expected(width));
        EXPECT_TRUE(check.complete) << n << ": " << check.problem;
        frames[std::stoi(m[1])] = fs::last_write_time(e.path());
    }
    return frames;
}

size_t temporary_files(const fs::path& folder) {
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(folder)) n += e.path().filename().string().find(".tmp-") != std::string::npos;
    return n;
}

int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
}

TEST(BatchCli, ResumeAfterKillNineRendersOnlyWhatIsMissingAndEveryFrameEndsValid) {
    const kao::test::ScratchDir dir("batch_kill");
    const fs::path frames = dir / "frames";
    write(dir / "shot.json", square_shot(frames / "f.####.exr", 240, 24));
    const std::string args = "render " + (dir / "shot.json").string() + " --frames 1-60";
    const kao::test::BackgroundRun run = kao::test::start_tool(KAO_BINARY, args, dir);
    ASSERT_TRUE(kao::test::wait_for_output(run, "FRAME 4 DONE", 60)) << kao::test::slurp(run.out);
    ::kill(run.pid, SIGKILL);
    EXPECT_EQ(kao::test::wait_exit(run, 10), 128 + SIGKILL);
    const auto before = complete_frames(frames, 240);  // every file at a final path is complete
    ASSERT_GE(before.size(), 4u);
    ASSERT_LT(before.size(), 60u) << "the batch finished before the kill: make its frames slower";

    const ToolRun r = run_kao(args + " --resume", dir);
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_EQ(count(r.out, " SKIPPED "), int(before.size())) << r.out;
    EXPECT_EQ(count(r.out, " DONE "), 60 - int(before.size())) << r.out;
    const auto after = complete_frames(frames, 240);
    EXPECT_EQ(after.size(), 60u);
    for (const auto& [frame, time] : before) EXPECT_EQ(after.at(frame), time) << "frame " << frame << " was rendered again";
    EXPECT_EQ(temporary_files(frames), 0u);  // the killed writer's leftover went with its frame
}

TEST(BatchCli, ResumeRendersATruncatedFrameAgain) {
    const kao::test::ScratchDir dir("batch_truncated");
    write(dir / "shot.json", square_shot(dir / "f.####.exr", 64, 2));
    const std::string args = "render " + (dir / "shot.json").string() + " --frames 1-3";
    ASSERT_EQ(run_kao(args, dir).code, 0);
    const std::string second = frame_path(dir, 2);
    fs::resize_file(second, fs::file_size(second) / 2);
    ASSERT_FALSE(kao::check_exr_frame(second, expected(64)).complete);
    const ToolRun r = run_kao(args + " --resume", dir);
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("FRAME 1 SKIPPED"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("FRAME 2 RENDERING AGAIN"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("FRAME 2 DONE"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("FRAME 3 SKIPPED"), std::string::npos) << r.out;
    EXPECT_TRUE(kao::check_exr_frame(second, expected(64)).complete);
}

TEST(BatchCli, SigtermStopsWithinSecondsKeepsFinishedFramesAndLeavesNoPartialFile) {
    const kao::test::ScratchDir dir("batch_sigterm");
    const fs::path frames = dir / "frames";
    write(dir / "shot.json", square_shot(frames / "f.####.exr", 320, 64));
    const kao::test::BackgroundRun run =
        kao::test::start_tool(KAO_BINARY, "render " + (dir / "shot.json").string() + " --frames 1-200", dir);
    ASSERT_TRUE(kao::test::wait_for_output(run, "FRAME 2 DONE", 60)) << kao::test::slurp(run.out);
    ::kill(run.pid, SIGTERM);
    EXPECT_EQ(kao::test::wait_exit(run, 5), 128 + SIGTERM);  // within a few seconds
    const std::string out = kao::test::slurp(run.out);
    EXPECT_NE(out.find("STOPPED by SIGTERM"), std::string::npos) << out;
    EXPECT_NE(out.find("SUMMARY"), std::string::npos) << out;
    const auto done = complete_frames(frames, 320);
    EXPECT_EQ(int(done.size()), count(out, " DONE ")) << out;
    EXPECT_LT(done.size(), 200u);
    EXPECT_EQ(temporary_files(frames), 0u);
}

// A second signal while the first is being honoured exits at once, still with 128 + signal, and
// still leaves no temporary file (the handler removes the one being written).
TEST(BatchCli, ASecondSigintExitsAtOnceLeavingNoTemporaryFile) {
    const kao::test::ScratchDir dir("batch_sigint_twice");
    const fs::path frames = dir / "frames";
    write(dir / "shot.json", square_shot(frames / "f.####.exr", 320, 64));
    const kao::test::BackgroundRun run =
        kao::test::start_tool(KAO_BINARY, "render " + (dir / "shot.json").string() + " --frames 1-200", dir);
    ASSERT_TRUE(kao::test::wait_for_output(run, "FRAME 1 DONE", 60)) << kao::test::slurp(run.out);
    ::kill(run.pid, SIGINT);
    ::kill(run.pid, SIGINT);
    EXPECT_EQ(kao::test::wait_exit(run, 5), 128 + SIGINT);
    complete_frames(frames, 320);  // every file at a final path is complete
    EXPECT_EQ(temporary_files(frames), 0u);
}

TEST(BatchCli, AnOutputFolderThatCannotBeWrittenIsBadInputBeforeAnyFrame) {
    const kao::test::ScratchDir dir("batch_unwritable");
    write(dir / "in_the_way", "a file where a folder should be");
    write(dir / "shot.json", square_shot(dir / "in_the_way/frames/f.####.exr", 64, 1));
    const ToolRun r = run_kao("render " + (dir / "shot.json").string() + " --frames 1-3", dir);
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find((dir / "in_the_way/frames").string()), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("FRAME"), std::string::npos) << r.out;
    const ToolRun check = run_kao("check " + (dir / "shot.json").string(), dir);
    EXPECT_EQ(check.code, 2) << check.out << check.err;
}

// A file-size limit stands for a full disk: the frames that do not fit fail with the system's
// reason, the batch goes on and says which failed, and the frames already there stay as they were.
TEST(BatchCli, AFullDiskFailsTheFramesThatDoNotFitAndLeavesEarlierFramesUntouched) {
    const kao::test::ScratchDir dir("batch_full");
    write(dir / "shot.json", square_shot(dir / "f.####.exr", 96, 2));
    ASSERT_EQ(run_kao("render " + (dir / "shot.json").string() + " --frames 1-2", dir).code, 0);
    const auto before = complete_frames(dir, 96);
    const std::string one = kao::test::slurp(frame_path(dir, 1));
    ASSERT_GT(one.size(), 4096u);
    const std::string cmd = "ulimit -f 2; exec " + std::string(KAO_BINARY) + " render " + (dir / "shot.json").string() +
                            " --frames 1-3";
    const ToolRun r = kao::test::run_tool("/bin/bash", "-c '" + cmd + "'", dir);
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("FRAME 1 FAILED"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("File too large"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("failed frames: 1 2 3"), std::string::npos) << r.out;
    EXPECT_EQ(kao::test::slurp(frame_path(dir, 1)), one);
    EXPECT_EQ(complete_frames(dir, 96), before);
    EXPECT_FALSE(fs::exists(frame_path(dir, 3)));
    EXPECT_EQ(temporary_files(dir), 0u);
}

TEST(BatchCli, AMissingOrCorruptPhotoIsBadInputNamingItBeforeAnyFrame) {
    const kao::test::ScratchDir dir("batch_photo");
    const fs::path lee = fs::path(KAO_SOURCE_DIR) / "scenes/faces/lee";
    const std::string png = kao::test::slurp(lee / "front.png");
    write(dir / "front.png", png.substr(0, png.size() / 3));  // cut: the header reads, the pixels do not
    for (const std::string& front : {(dir / "front.png").string(), (dir / "absent.png").string()}) {
        nlohmann::json face = nlohmann::json::parse(std::ifstream(lee / "face.json"));
        face["photos"]["front"]["image"] = front;
        face["photos"]["side"]["image"] = (lee / "side.png").string();
        write(dir / "face.json", face.dump(1));
        write(dir / "shot.json", face_shot(dir / "out/f.####.exr", (dir / "face.json").string()));
        for (const std::string command : {"check", "render"}) {
            const ToolRun r = run_kao(command + " " + (dir / "shot.json").string() + " --frames 1-2", dir);
            EXPECT_EQ(r.code, 2) << command << " " << front << "\n" << r.out << r.err;
            EXPECT_NE(r.err.find(front), std::string::npos) << r.err;
            EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
        }
        EXPECT_FALSE(fs::exists(dir / "out/f.0001.exr"));
    }
}

TEST(BatchCli, ThreadsComeFromTheOptionElseSlurmElseTheMachine) {
    const kao::test::ScratchDir dir("batch_threads");
    write(dir / "shot.json", square_shot(dir / "f.####.exr", 32, 1));
    const std::string render = "render " + (dir / "shot.json").string() + " --frames 1";
    EXPECT_NE(run_kao(render + " --threads 3", dir).out.find("START 1 frames, 3 threads"), std::string::npos);
    const ToolRun slurm = kao::test::run_tool("SLURM_CPUS_PER_TASK=1 " + std::string(KAO_BINARY), render, dir);
    EXPECT_NE(slurm.out.find("START 1 frames, 1 threads"), std::string::npos) << slurm.out;
    const ToolRun both = kao::test::run_tool("SLURM_CPUS_PER_TASK=1 " + std::string(KAO_BINARY), render + " --threads 2", dir);
    EXPECT_NE(both.out.find("START 1 frames, 2 threads"), std::string::npos) << both.out;
    const ToolRun bad = kao::test::run_tool("SLURM_CPUS_PER_TASK=lots " + std::string(KAO_BINARY), render, dir);
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("SLURM_CPUS_PER_TASK"), std::string::npos) << bad.err;
}

TEST(BatchCli, WithoutTheOptionOrSlurmThreadsAreTheCpuSetsCpus) {
    const kao::test::ScratchDir dir("batch_cpu_set");
    write(dir / "shot.json", square_shot(dir / "f.####.exr", 32, 1));
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    ASSERT_EQ(sched_getaffinity(0, sizeof allowed, &allowed), 0);
    int first = 0;
    while (!CPU_ISSET(first, &allowed)) ++first;
    const std::string render = "render " + (dir / "shot.json").string() + " --frames 1 --log-json " + (dir / "log.jsonl").string();
    const ToolRun one = kao::test::run_tool("env -u SLURM_CPUS_PER_TASK taskset -c " + std::to_string(first) + " " + KAO_BINARY,
                                            render, dir);
    ASSERT_EQ(one.code, 0) << one.out << one.err;
    EXPECT_NE(one.out.find("START 1 frames, 1 threads"), std::string::npos) << one.out;
    const std::string log = kao::test::slurp(dir / "log.jsonl");
    EXPECT_EQ(nlohmann::json::parse(log.substr(0, log.find('\n')))["threads"], 1) << log;
    const ToolRun all = kao::test::run_tool("env -u SLURM_CPUS_PER_TASK " + std::string(KAO_BINARY), render, dir);
    EXPECT_NE(all.out.find("START 1 frames, " + std::to_string(CPU_COUNT(&allowed)) + " threads"), std::string::npos) << all.out;
}

TEST(BatchCli, AWarningDuringARenderIsAJsonEvent) {
    const kao::test::ScratchDir dir("batch_warning_event");
    // An environment JPEG with damaged data: accepted with a warning under KAO_ACCEPT_DAMAGED_IMAGES=1.
    std::vector<unsigned char> px(256 * 256 * 3);
    unsigned state = 12345;
    for (unsigned char& v : px) v = (unsigned char)((state = state * 1103515245u + 12345u) >> 24);
    const std::string good = (dir / "good.jpg").string(), bad = (dir / "env.jpg").string();
    {
        auto out = OIIO::ImageOutput::create(good);
        ASSERT_TRUE(out && out->open(good, OIIO::ImageSpec(256, 256, 3, OIIO::TypeDesc::UINT8)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
        out->close();
    }
    std::string bytes = kao::test::slurp(good);
    for (size_t k = bytes.size() / 2; k < bytes.size() / 2 + 300; ++k) bytes[k] = char(bytes[k] ^ 0x5a);
    kao::test::write_file(bad, bytes);
    nlohmann::json shot = nlohmann::json::parse(square_shot(dir / "f.####.exr", 32, 1));
    shot["lights"] = nlohmann::json::array({{{"type", "environment"}, {"image", bad}, {"color_space", "sRGB"}}});
    write(dir / "shot.json", shot.dump());
    const fs::path log = dir / "log.jsonl";
    const ToolRun r = kao::test::run_tool("KAO_ACCEPT_DAMAGED_IMAGES=1 " + std::string(KAO_BINARY),
                                          "render " + (dir / "shot.json").string() + " --frames 1 --log-json " + log.string(), dir);
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.err.find("kao: warning: " + bad + ": "), std::string::npos) << r.err;
    std::vector<nlohmann::json> events;
    std::istringstream lines(kao::test::slurp(log));
    for (std::string line; std::getline(lines, line);) events.push_back(nlohmann::json::parse(line));
    std::vector<nlohmann::json> warnings;
    for (const nlohmann::json& e : events)
        if (e["event"] == "warning") warnings.push_back(e);
    ASSERT_EQ(warnings.size(), 1u) << kao::test::slurp(log);
    EXPECT_EQ(events.front()["event"], "start");
    EXPECT_EQ(warnings[0]["file"], bad);
    EXPECT_NE(warnings[0]["message"].get<std::string>().find("damaged"), std::string::npos) << warnings[0];
    EXPECT_NE(r.err.find("kao: warning: " + warnings[0]["message"].get<std::string>() + "\n"), std::string::npos)
        << "the stderr line's text: " << r.err;
    EXPECT_EQ(warnings[0]["time"].get<std::string>().size(), 24u);
}

TEST(BatchCli, AFaceBuildWarningDuringARenderIsAJsonEventNamingTheFace) {
    const kao::test::ScratchDir dir("batch_face_warning_event");
    const fs::path lee = fs::path(KAO_SOURCE_DIR) / "scenes/faces/lee";
    nlohmann::json face = nlohmann::json::parse(std::ifstream(lee / "face.json"));
    for (const char* photo : {"front", "side"})
        face["photos"][photo]["image"] = (lee / face["photos"][photo]["image"].get<std::string>()).string();
    face["photos"]["front"]["points"]["prn"][1] = face["photos"]["front"]["points"]["prn"][1].get<double>() + 60;
    write(dir / "face.json", face.dump(1));
    write(dir / "shot.json", face_shot(dir / "f.####.exr", (dir / "face.json").string()));
    const fs::path log = dir / "log.jsonl";
    const ToolRun r = run_kao("render " + (dir / "shot.json").string() + " --frames 1 --resolution 32x18 --samples 1 --log-json " +
                                  log.string(), dir);
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    const std::string prn = (dir / "face.json").string() + ": prn: the side photo puts it ";
    EXPECT_NE(r.err.find("kao: warning: " + prn), std::string::npos) << r.err;
    bool logged = false;
    std::istringstream lines(kao::test::slurp(log));
    for (std::string line; std::getline(lines, line);) {
        const nlohmann::json e = nlohmann::json::parse(line);
        if (e["event"] != "warning" || e["message"].get<std::string>().rfind(prn, 0) != 0) continue;
        logged = true;
        EXPECT_EQ(e["face"], "lee") << e;
        EXPECT_EQ(e["file"], (dir / "face.json").string()) << e;
    }
    EXPECT_TRUE(logged) << kao::test::slurp(log);
}

}  // namespace
