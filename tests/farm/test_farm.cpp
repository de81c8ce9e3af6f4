// SPDX-License-Identifier: Apache-2.0
// Farm rendering as a render manager drives it: `celfx job` writes an Open
// Job Description bundle, `openjd check` accepts it, `openjd run` renders it
// in chunks to the very bytes of a straight celfx run; a task stopped mid-chunk
// leaves no partial frame and its re-run redoes nothing already written; a
// bad job is refused with a message and no bundle.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "celfx_ofx/celfx_protocol.h"
#include "core/io/exr_io.h"
#include "ofx_support/runner/command_line.h"
#include "ofx_support/runner/openjd_bundle.h"
#include "tests/harness/celfx_cli.h"

namespace fs = std::filesystem;
using celfx::test::CliRun;
using celfx::test::contains;
using celfx::test::run_celfx;
using celfx::test::run_shell;

namespace {

const std::string kData = CELFX_TEST_DATA;
const std::string kOut = std::string(CELFX_TEST_OUT) + "/farm";
const std::string kOpenjd = CELFX_OPENJD;
constexpr int kFrames = 16;

std::string q(const std::string& s) { return "'" + s + "'"; }

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string frame_name(const std::string& prefix, int frame, const std::string& ext) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d", frame);
  return prefix + "." + buf + "." + ext;
}

// A fresh folder for one test.
fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(kOut) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A 16-frame 192x108 sequence in.0001.png.. made now from the 8-frame walk
// cycle of the test data (twice round), so no sequence is stored twice.
fs::path sequence(const fs::path& dir) {
  for (int f = 1; f <= kFrames; ++f)
    fs::copy_file(kData + "/characters/tux_small/walk-" + std::to_string((f - 1) % 8) + ".png",
                  dir / frame_name("in", f, "png"), fs::copy_options::overwrite_existing);
  return dir / "in.####.png";
}

// Every frame of `a` and `b` (patterns prefix.####.exr in their folders) has
// the same bytes.
void expect_same_frames(const fs::path& a_dir, const std::string& a, const fs::path& b_dir, const std::string& b) {
  for (int f = 1; f <= kFrames; ++f) {
    const fs::path pa = a_dir / frame_name(a, f, "exr"), pb = b_dir / frame_name(b, f, "exr");
    ASSERT_TRUE(fs::exists(pa)) << pa;
    ASSERT_TRUE(fs::exists(pb)) << pb;
    EXPECT_TRUE(slurp(pa) == slurp(pb)) << pa << " and " << pb << " differ";
  }
}

std::vector<std::string> temporaries_in(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(dir))
    if (contains(e.path().filename().string(), ".celfx-tmp-")) found.push_back(e.path().string());
  return found;
}

std::string last_line(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  const auto nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

bool have_openjd() { return !kOpenjd.empty() && ::access(kOpenjd.c_str(), X_OK) == 0; }


// Writes the bundle for `args` (the usual celfx arguments) in dir/bundle,
// checks it with `openjd check`, runs it with `openjd run` in chunks of 5
// frames (TaskSeconds=0: no resizing, so the chunks are what the test asks),
// then renders `args` straight and compares every frame's bytes.
void bundle_runs_like_a_straight_render(const fs::path& dir, const std::string& args_to_out,
                                        const std::string& straight_args) {
  if (!have_openjd()) GTEST_SKIP() << "openjd not found (scripts/install-deps.sh installs it)";
  const fs::path bundle = dir / "bundle";
  CliRun job = run_celfx("job --openjd " + q(bundle.string()) + " " + args_to_out);
  ASSERT_EQ(job.code, 0) << job.output;
  ASSERT_TRUE(fs::exists(bundle / "template.yaml"));
  ASSERT_TRUE(fs::exists(bundle / "parameter_values.yaml"));

  CliRun check = run_shell(q(kOpenjd) + " check " + q((bundle / "template.yaml").string()));
  ASSERT_EQ(check.code, 0) << check.output;
  EXPECT_TRUE(contains(check.output, "passes validation")) << check.output;

  CliRun run = run_shell(q(kOpenjd) + " run " + q((bundle / "template.yaml").string()) + " -p file://" +
                         q((bundle / "run_parameters.yaml").string()) + " -p ChunkSize=5 -p TaskSeconds=0");
  ASSERT_EQ(run.code, 0) << run.output;
  size_t tasks = 0;
  for (size_t at = run.output.find("Frame(CHUNK[INT]) = "); at != std::string::npos;
       at = run.output.find("Frame(CHUNK[INT]) = ", at + 1))
    ++tasks;
  EXPECT_GE(tasks, 3u) << "16 frames in chunks of about 5 make several tasks:\n" << run.output;
  EXPECT_TRUE(contains(run.output, "openjd_progress: 100")) << run.output;
  EXPECT_TRUE(contains(run.output, "celfx: frame 16 done")) << run.output;

  CliRun straight = run_celfx(straight_args);
  ASSERT_EQ(straight.code, 0) << straight.output;
  expect_same_frames(dir, "out", dir, "ref");
  EXPECT_TRUE(temporaries_in(dir).empty());
}

// celfx started directly, its output read line by line, stopped with `sig`
// once `after` frames are done. Returns its exit status and output.
CliRun run_and_stop(const std::string& args, int after, int sig) {
  CliRun r;
  int fds[2];
  if (::pipe(fds) != 0) return r;
  const std::string cmd = "OFX_PLUGIN_PATH=" + q(CELFX_BUNDLE_DIR) + " OCIO= exec " +
                          q(std::string(CELFX_BIN_DIR) + "/celfx") + " " + args + " 2>&1";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  FILE* in = ::fdopen(fds[0], "r");
  char line[4096];
  int done = 0;
  bool sent = false;
  while (std::fgets(line, sizeof line, in)) {
    r.output += line;
    if (contains(line, " done (")) ++done;
    if (!sent && done >= after) {
      ::kill(pid, sig);
      sent = true;
    }
  }
  std::fclose(in);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return r;
}

// A node slow enough per frame that a stop lands mid-chunk.
const std::string kSlowNode = " --fx org.celfx.Blur size=30,30 --threads 1";

}  // namespace

TEST(Farm, PassthroughBundleRunsLikeAStraightRender) {
  const fs::path dir = fresh("passthrough");
  const std::string in = q(sequence(dir).string());
  bundle_runs_like_a_straight_render(dir, in + " -o " + q((dir / "out.####.exr").string()),
                                     in + " -o " + q((dir / "ref.####.exr").string()));
}

TEST(Farm, ShadowCasterWithBackgroundBundleRunsLikeAStraightRender) {
  const fs::path dir = fresh("shadow");
  const std::string args = q(sequence(dir).string()) + " --fx org.celfx.ShadowCaster --clip Background=" +
                           q(kData + "/backgrounds/small/meadow_192x108.png");
  bundle_runs_like_a_straight_render(dir, args + " -o " + q((dir / "out.####.exr").string()),
                                     args + " -o " + q((dir / "ref.####.exr").string()));
}

TEST(Farm, KeyframedSequenceBundleRunsLikeAStraightRender) {
  const fs::path dir = fresh("keyframed");
  const std::string args = q(sequence(dir).string()) + " --frames 1-16 --fx org.celfx.Blur 'size=1,1@1;6,2@16'";
  bundle_runs_like_a_straight_render(dir, args + " -o " + q((dir / "out.####.exr").string()),
                                     args + " -o " + q((dir / "ref.####.exr").string()));
}

// What lets the bundle run on another machine: the paths are PATH job
// parameters with their data flow, the values apart from the template.
TEST(Farm, BundleMakesPathsJobParameters) {
  const fs::path dir = fresh("params");
  const std::string bg = kData + "/backgrounds/small/meadow_192x108.png";
  CliRun job = run_celfx("job --openjd " + q((dir / "bundle").string()) + " --chunk-size 4 " +
                         q(sequence(dir).string()) + " --fx org.celfx.ShadowCaster --clip Background=" + q(bg) +
                         " -o " + q((dir / "out.####.exr").string()));
  ASSERT_EQ(job.code, 0) << job.output;
  const std::string t = slurp(dir / "bundle/template.yaml"), v = slurp(dir / "bundle/parameter_values.yaml");
  for (const char* s : {"specificationVersion: jobtemplate-2023-09", "extensions: [TASK_CHUNKING]",
                        "- name: InputDir\n  type: PATH\n  objectType: DIRECTORY\n  dataFlow: IN",
                        "- name: Node1Background\n  type: PATH\n  objectType: FILE\n  dataFlow: IN",
                        "- name: OutputDir\n  type: PATH\n  objectType: DIRECTORY\n  dataFlow: OUT",
                        "type: CHUNK[INT]", "rangeConstraint: CONTIGUOUS", "\"--skip-existing\"",
                        "\"--progress-lines\"", "openjd_progress:", "\"{{Task.Param.Frame}}\"",
                        "\"Background={{Param.Node1Background}}\""})
    EXPECT_TRUE(contains(t, s)) << s << "\n" << t;
  // No machine's paths in the template: they are values.
  EXPECT_FALSE(contains(t, dir.string())) << t;
  EXPECT_TRUE(contains(v, "- name: Node1Background\n  value: \"" + fs::absolute(bg).lexically_normal().string() + "\""))
      << v;
  EXPECT_TRUE(contains(v, "- name: ChunkSize\n  value: 4\n")) << v;
  EXPECT_TRUE(contains(v, "- name: Frames\n  value: \"1-16\"\n")) << v;
}

// SIGTERM mid-chunk (a render manager's cancel): the frame being written is
// deleted, the last line names it; the re-run skips the finished frames and
// ends with the bytes of a straight run.
TEST(Farm, StoppedTaskLeavesNoPartialFrameAndResumes) {
  const fs::path dir = fresh("sigterm");
  const std::string in = q(sequence(dir).string());
  const std::string out = q((dir / "out.####.exr").string());
  CliRun stopped = run_and_stop(in + kSlowNode + " --progress-lines --skip-existing -o " + out, 3, SIGTERM);
  ASSERT_EQ(stopped.code, 1) << stopped.output;
  EXPECT_TRUE(contains(last_line(stopped.output), "stopped by a signal")) << stopped.output;
  EXPECT_TRUE(contains(last_line(stopped.output), "celfx: error: frame ")) << stopped.output;
  EXPECT_TRUE(temporaries_in(dir).empty());
  int written = 0;
  for (int f = 1; f <= kFrames; ++f) written += fs::exists(dir / frame_name("out", f, "exr"));
  ASSERT_GE(written, 3);
  ASSERT_LT(written, kFrames) << "the stop came after the last frame; the test proves nothing";

  CliRun resumed = run_celfx(in + kSlowNode + " --progress-lines --skip-existing -o " + out);
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_TRUE(contains(resumed.output, "(" + std::to_string(written) + " already written, skipped)")) << resumed.output;
  EXPECT_TRUE(contains(resumed.output, "celfx: frame 1 skipped, already written (1/16)")) << resumed.output;
  ASSERT_EQ(run_celfx(in + kSlowNode + " -o " + q((dir / "ref.####.exr").string())).code, 0);
  expect_same_frames(dir, "out", dir, "ref");
}

// SIGKILL mid-chunk (pre-empted machine) cannot clean up: a temporary may be
// left, and a frame may be cut short by a crash. The re-run deletes stale
// temporaries, re-renders the cut frame (it does not read back whole) and
// ends with the bytes of a straight run.
TEST(Farm, KilledTaskLeftoversAreCleanedOnResume) {
  const fs::path dir = fresh("sigkill");
  const std::string in = q(sequence(dir).string());
  const std::string out = q((dir / "out.####.exr").string());
  CliRun killed = run_and_stop(in + kSlowNode + " --progress-lines --skip-existing -o " + out, 2, SIGKILL);
  ASSERT_EQ(killed.signal, SIGKILL) << killed.output;
  ASSERT_FALSE(fs::exists(dir / frame_name("out", kFrames, "exr")));
  // What a kill during a write leaves (pid 2^22 + 1 is above Linux's pid_max
  // default, so never a live process), and a frame cut short.
  { std::ofstream(dir / ".out.0015.exr.celfx-tmp-4194305-0.exr") << "partial"; }
  const fs::path first = dir / frame_name("out", 1, "exr");
  ASSERT_TRUE(fs::exists(first));
  fs::resize_file(first, fs::file_size(first) / 2);

  CliRun resumed = run_celfx(in + kSlowNode + " --progress-lines --skip-existing -o " + out);
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_TRUE(contains(resumed.output, "celfx: frame 1 done (1/16)")) << "a cut frame is rendered again\n"
                                                                      << resumed.output;
  EXPECT_TRUE(contains(resumed.output, "celfx: frame 2 skipped, already written (2/16)")) << resumed.output;
  EXPECT_TRUE(temporaries_in(dir).empty());
  ASSERT_EQ(run_celfx(in + kSlowNode + " -o " + q((dir / "ref.####.exr").string())).code, 0);
  expect_same_frames(dir, "out", dir, "ref");
}

// A task that fails says which frame and why on its last line.
TEST(Farm, FailedTaskNamesTheFrameOnItsLastLine) {
  const fs::path dir = fresh("failed");
  const std::string in = q(sequence(dir).string());
  { std::ofstream(dir / frame_name("in", 5, "png"), std::ios::trunc) << "not a png"; }
  CliRun r = run_celfx(in + " --progress-lines -o " + q((dir / "out.####.exr").string()));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(contains(last_line(r.output), "celfx: error: frame 5: ")) << r.output;
  EXPECT_TRUE(contains(r.output, "celfx: frame 4 done (4/16)")) << r.output;
  EXPECT_FALSE(fs::exists(dir / frame_name("out", 5, "exr")));
}

// Bad jobs: a clear message naming the culprit, exit status 2 (command line)
// or 1 (files), and no bundle.
TEST(Farm, JobRefusesAnOutputWithoutFrameTokenForManyFrames) {
  const fs::path dir = fresh("bad_token");
  CliRun r = run_celfx("job --openjd " + q((dir / "bundle").string()) + " " + q(sequence(dir).string()) + " -o " +
                       q((dir / "out.exr").string()));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "out.exr names one file but 16 frames")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "bundle"));
}

TEST(Farm, JobRefusesChunkSizeZero) {
  const fs::path dir = fresh("bad_chunk");
  CliRun r = run_celfx("job --openjd " + q((dir / "bundle").string()) + " --chunk-size 0 " +
                       q(sequence(dir).string()) + " -o " + q((dir / "out.####.exr").string()));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "--chunk-size expects a whole number of frames, 1 or more, got '0'")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "bundle"));
}

TEST(Farm, JobRefusesPathsThatDoNotExist) {
  const fs::path dir = fresh("bad_path");
  const std::string bundle = q((dir / "bundle").string()), out = q((dir / "out.####.exr").string());
  const std::string in = q(sequence(dir).string());
  CliRun no_input = run_celfx("job --openjd " + bundle + " " + q((dir / "nope.####.exr").string()) + " -o " + out);
  EXPECT_EQ(no_input.code, 1) << no_input.output;
  EXPECT_TRUE(contains(no_input.output, "nope.####.exr")) << no_input.output;

  CliRun no_clip = run_celfx("job --openjd " + bundle + " " + in + " --fx org.celfx.ShadowCaster --clip Background=" +
                             q((dir / "missing_bg.png").string()) + " -o " + out);
  EXPECT_EQ(no_clip.code, 1) << no_clip.output;
  EXPECT_TRUE(contains(no_clip.output, "--clip Background " + (dir / "missing_bg.png").string() + " does not exist"))
      << no_clip.output;

  CliRun no_out_dir = run_celfx("job --openjd " + bundle + " " + in + " -o " + q((dir / "no/out.####.exr").string()));
  EXPECT_EQ(no_out_dir.code, 1) << no_out_dir.output;
  EXPECT_TRUE(contains(no_out_dir.output, "the folder " + (dir / "no").string() + " does not exist"))
      << no_out_dir.output;
  EXPECT_FALSE(fs::exists(dir / "bundle"));
}

TEST(Farm, OpenjdRangeJoinsRunsOfFrames) {
  using celfx::runner::openjd_range;
  EXPECT_EQ(openjd_range({1, 2, 3, 4}), "1-4");
  EXPECT_EQ(openjd_range({1, 2, 3, 5, 7, 8}), "1-3,5,7-8");
  EXPECT_EQ(openjd_range({7}), "7");
  EXPECT_EQ(openjd_range({-2, -1, 0, 1}), "-2-1");
}

// A node with work shared by many frames (kCelfxParamSharedWork; HairInbetween
// with a simulationCache, below) gets a SharedWork step, run once before Render. The bundle
// is written here as `celfx job` writes it for such a node.
TEST(Farm, SharedWorkIsAStepRenderDependsOn) {
  const fs::path dir = fresh("shared_work");
  celfx::runner::Job job;
  ASSERT_TRUE(celfx::runner::parse_command_line(job, {"job", "--openjd", (dir / "bundle").string(),
                                                      sequence(dir).string(), "-o", (dir / "out.####.exr").string()})
                  .is_ok());
  celfx::runner::BundleSpec spec;
  for (int f = 1; f <= kFrames; ++f) spec.frames.push_back(f);
  spec.chunk_size = 8;
  spec.celfx = std::string(CELFX_BIN_DIR) + "/celfx";
  spec.shared_work = {"org.example.Sim: simulation cache"};
  ASSERT_TRUE(celfx::runner::write_openjd_bundle(job, spec).is_ok());
  const std::string t = slurp(dir / "bundle/template.yaml");
  for (const char* s : {"- name: SharedWork\n", "simulation cache", "  dependencies:\n  - dependsOn: SharedWork\n",
                        "\"--shared-work-only\"", "\"{{Param.Frames}}\""})
    EXPECT_TRUE(contains(t, s)) << s << "\n" << t;
  EXPECT_LT(t.find("- name: SharedWork"), t.find("- name: Render")) << t;

  if (!have_openjd()) GTEST_SKIP() << "openjd not found (scripts/install-deps.sh installs it)";
  const std::string tpl = q((dir / "bundle/template.yaml").string());
  CliRun check = run_shell(q(kOpenjd) + " check " + tpl);
  ASSERT_EQ(check.code, 0) << check.output;
  CliRun shared = run_shell(q(kOpenjd) + " run " + tpl + " --step SharedWork -p file://" +
                            q((dir / "bundle/run_parameters.yaml").string()));
  ASSERT_EQ(shared.code, 0) << shared.output;
  EXPECT_TRUE(contains(shared.output, "celfx: shared work of frames 1-16: none")) << shared.output;
  EXPECT_FALSE(fs::exists(dir / frame_name("out", 1, "exr"))) << "the shared step writes no frame";
  // Render with its dependencies: SharedWork first, then the frames.
  CliRun all = run_shell(q(kOpenjd) + " run " + tpl + " --step Render --run-dependencies -p file://" +
                         q((dir / "bundle/run_parameters.yaml").string()) + " -p TaskSeconds=0");
  ASSERT_EQ(all.code, 0) << all.output;
  const auto shared_at = all.output.find("celfx: shared work of frames"), frame_at = all.output.find("celfx: frame 1 done");
  ASSERT_NE(shared_at, std::string::npos) << all.output;
  ASSERT_NE(frame_at, std::string::npos) << all.output;
  EXPECT_LT(shared_at, frame_at) << all.output;
  EXPECT_TRUE(fs::exists(dir / frame_name("out", kFrames, "exr")));
}

// HairInbetween with a simulationCache declares shared work: `celfx job`
// gives the job a SharedWork step that simulates every key interval (and
// the free motion past the last key) once and writes their files; the
// Render tasks (chunks of 3 frames) read them and rewrite none; the frames
// have the pixels of a straight render, bit for bit (HairInbetween's EXR
// keys give the outputs a capture date, so the files' bytes differ by it).
// `keys`: frame -> the test key copied there; `files`: the simulation
// files the shared work must write (sim.<frame>.hsim).
void check_hair_shared_work(const std::string& name, const std::vector<std::pair<int, std::string>>& keys,
                            const std::string& frames, int last, const std::vector<int>& files) {
  const fs::path dir = fresh(name);
  for (const auto& [frame, key] : keys) fs::copy_file(kData + "/hair/" + key, dir / frame_name("k", frame, "exr"));
  const std::string args = q((dir / "k.####.exr").string()) + " --frames " + frames + " --fx org.celfx.HairInbetween " +
                           q("simulationCache=" + (dir / "sim.####.hsim").string());
  const fs::path bundle = dir / "bundle";
  CliRun job = run_celfx("job --openjd " + q(bundle.string()) + " " + args + " -o " + q((dir / "out.####.exr").string()));
  ASSERT_EQ(job.code, 0) << job.output;
  const std::string t = slurp(bundle / "template.yaml");
  EXPECT_TRUE(contains(t, "- name: SharedWork\n")) << t;
  EXPECT_TRUE(contains(t, "org.celfx.HairInbetween: simulate key intervals once into simulationCache")) << t;
  EXPECT_TRUE(contains(t, "  dependencies:\n  - dependsOn: SharedWork\n")) << t;

  if (!have_openjd()) GTEST_SKIP() << "openjd not found (scripts/install-deps.sh installs it)";
  const std::string tpl = q((bundle / "template.yaml").string());
  const std::string params = " -p file://" + q((bundle / "run_parameters.yaml").string());
  CliRun shared = run_shell(q(kOpenjd) + " run " + tpl + " --step SharedWork" + params);
  ASSERT_EQ(shared.code, 0) << shared.output;
  EXPECT_TRUE(contains(shared.output, "celfx: shared work of frames " + frames + ": done")) << shared.output;
  EXPECT_FALSE(fs::exists(dir / frame_name("out", 1, "exr"))) << "the shared step writes no frame";
  std::vector<fs::file_time_type> written;
  std::vector<std::string> bytes;
  for (int f : files) {
    const fs::path file = dir / frame_name("sim", f, "hsim");
    ASSERT_TRUE(fs::exists(file)) << file << "\n" << shared.output;
    written.push_back(fs::last_write_time(file));
    bytes.push_back(slurp(file));
  }

  CliRun render = run_shell(q(kOpenjd) + " run " + tpl + " --step Render" + params + " -p ChunkSize=3 -p TaskSeconds=0");
  ASSERT_EQ(render.code, 0) << render.output;
  EXPECT_TRUE(contains(render.output, "celfx: frame " + std::to_string(last) + " done")) << render.output;
  // Read, not simulated again: a task that simulates rewrites the file.
  for (size_t i = 0; i < files.size(); ++i) {
    const fs::path file = dir / frame_name("sim", files[i], "hsim");
    EXPECT_TRUE(fs::last_write_time(file) == written[i]) << file;
    EXPECT_EQ(slurp(file), bytes[i]) << file;
  }

  const std::string plain = q((dir / "k.####.exr").string()) + " --frames " + frames + " --fx org.celfx.HairInbetween";
  CliRun straight = run_celfx(plain + " -o " + q((dir / "ref.####.exr").string()));
  ASSERT_EQ(straight.code, 0) << straight.output;
  for (int f = 1; f <= last; ++f) {
    celfx::LayerSet a, b;
    ASSERT_TRUE(celfx::read_layers(a, (dir / frame_name("out", f, "exr")).string())) << f;
    ASSERT_TRUE(celfx::read_layers(b, (dir / frame_name("ref", f, "exr")).string())) << f;
    ASSERT_EQ(a.layers.size(), b.layers.size()) << f;
    for (const celfx::Layer& l : a.layers) {
      const celfx::Layer* m = b.find(l.name);
      ASSERT_TRUE(m) << l.name;
      const celfx::Roi& r = l.image.bounds();
      ASSERT_EQ(r, m->image.bounds());
      ASSERT_EQ(l.image.nchannels(), m->image.nchannels());
      for (int y = r.y1; y < r.y2; ++y)
        ASSERT_EQ(std::memcmp(l.image.pixel(r.x1, y), m->image.pixel(r.x1, y),
                              sizeof(float) * size_t(r.width()) * size_t(l.image.nchannels())),
                  0)
            << "frame " << f << " layer " << l.name << " row " << y;
    }
  }
}

TEST(Farm, HairInbetweenSimulatesOnceInSharedWork) {
  check_hair_shared_work("hair_shared", {{1, "keys.0001.exr"}, {5, "keys.0013.exr"}, {9, "keys.0001.exr"}}, "1-9", 9,
                         {1, 5});
}

// Past the last key (frames 6-12 after key 5) the free motion too: its run
// is simulated once, into sim.0005.hsim, and every task reads it (before,
// each task simulated it, and the file was not written).
TEST(Farm, HairInbetweenFreeMotionSimulatesOnceInSharedWork) {
  check_hair_shared_work("hair_shared_free", {{1, "keys.0001.exr"}, {5, "keys.0013.exr"}}, "1-12", 12, {1, 5});
}
