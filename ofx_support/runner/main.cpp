// SPDX-License-Identifier: Apache-2.0
// celfx: runs celfx OFX nodes (and any OFX image effect) on multi-layer
// images through the OFX host, with the very bundles a compositing
// application loads. Exit status: 0 success, 1 failure, 2 bad command line.
#include <unistd.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>

#include "celfx_ofx/celfx_protocol.h"
#include "core/effect/effect.h"
#include "core/io/sequence.h"
#include "core/io/temp_file.h"
#include "ofx_support/host/host.h"
#include "ofx_support/runner/command_line.h"
#include "ofx_support/runner/frame_writer.h"
#include "ofx_support/runner/inputs.h"
#include "ofx_support/runner/openjd_bundle.h"
#include "ofx_support/runner/output.h"
#include "ofx_support/runner/param_text.h"
#include "ofx_support/runner/pipeline.h"
#include "ofx_support/runner/resume.h"
#include "ofx_support/runner/timings.h"

namespace fs = std::filesystem;
using namespace celfx;
using namespace celfx::runner;

namespace {

int fail(const std::string& message, int code = 1) {
  std::cerr << "celfx: error: " << message << "\n";
  return code;
}

// Bundles installed beside the runner (<prefix>/bin/celfx and
// <prefix>/OFX/Plugins, as the install rule and the build tree lay them out).
std::string bundles_beside_executable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path dir = exe.parent_path().parent_path() / "OFX" / "Plugins";
  return fs::is_directory(dir, ec) ? dir.string() : "";
}

void scan_plugins(host::PluginCache& cache, const Job& job) {
  std::vector<std::string> dirs = job.plugin_paths;
  if (std::string beside = bundles_beside_executable(); !beside.empty()) dirs.push_back(beside);
  cache.scan(dirs);
  cache.scan_default();
  if (job.verbose || job.mode == Job::Mode::List)
    for (const auto& d : cache.diagnostics()) std::cerr << "celfx: warning: " << d << "\n";
}

std::string number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string value_text(const host::ParamInfo& p) {
  if (p.is_string()) return "\"" + p.default_string + "\"";
  if (!p.options.empty()) {
    int i = int(p.default_value[0]);
    return i >= 0 && size_t(i) < p.options.size() ? p.options[size_t(i)] : number(i);
  }
  std::string s;
  for (int i = 0; i < p.dimension; ++i) s += (i ? "," : "") + number(p.default_value[size_t(i)]);
  return s;
}

int cmd_list(host::PluginCache& cache) {
  for (const auto& p : cache.plugins())
    std::cout << p.id << "  " << p.version_major << "." << p.version_minor << "  " << p.label << "  ["
              << p.group << "]  " << p.bundle_path << "\n";
  return 0;
}

int cmd_info(host::PluginCache& cache, const std::string& id) {
  host::Plugin* plugin = cache.find(id);
  if (!plugin) return fail("unknown plugin '" + id + "' (see celfx list)");
  auto desc = plugin->describe();
  if (!desc) return fail(desc.status().message());
  const host::EffectDescriptor& d = *desc.value();
  const host::PluginInfo& info = plugin->info();
  std::cout << info.id << " " << info.version_major << "." << info.version_minor << " — " << info.label << "\n";
  if (!info.description.empty()) std::cout << "  " << info.description << "\n";
  if (!info.version_label.empty()) std::cout << "  version: " << info.version_label << "\n";
  std::cout << "  context: " << d.context << ", group: " << info.group << ", thread safety: " << d.thread_safety
            << "\n\nClips:\n";
  for (const auto& c : d.clips) {
    if (c.name == "Output") continue;
    std::cout << "  " << std::left << std::setw(14) << c.name << " " << c.label << (c.optional ? " (optional)" : "")
              << (c.temporal ? " (reads other frames)" : "") << "\n";
  }
  std::cout << "\nParameters:\n";
  for (const auto& p : d.params) {
    if (!p.has_value() || p.secret) continue;
    std::cout << "  " << std::left << std::setw(14) << p.name << " " << std::setw(9) << short_type_name(p.type)
              << " default " << value_text(p);
    if (p.has_range && !p.is_string() && p.options.empty() && p.type != "OfxParamTypeBoolean" &&
        p.min[0] > -1e300 && p.max[0] < 1e300)
      std::cout << "  range [" << number(p.min[0]) << ", " << number(p.max[0]) << "]";
    if (!p.options.empty()) {
      std::cout << "  options:";
      for (size_t i = 0; i < p.options.size(); ++i) std::cout << (i ? ", " : " ") << p.options[i];
    }
    std::cout << "\n";
    if (!p.hint.empty()) std::cout << "      " << p.hint << "\n";
  }
  std::cout << "\nOutput layers:\n";
  std::vector<OutputLayer> layers;
  if (const host::ParamInfo* spec = d.find_param(kCelfxParamOutputLayers))
    layers = parse_output_layers(spec->default_string);
  if (layers.empty()) layers.push_back({kMainLayer, {"R", "G", "B", "A"}});
  for (const auto& l : layers) {
    std::cout << "  " << l.name << " (";
    for (size_t i = 0; i < l.channels.size(); ++i) std::cout << (i ? "," : "") << l.channels[i];
    std::cout << ")\n";
  }
  return 0;
}

// Progress: a bar on a terminal; else (or with --progress-lines) one line per
// frame, the form render managers parse ("celfx: frame N done (k/n)").
class Progress {
 public:
  Progress(const Job& job, size_t total)
      : lines_(job.progress_lines || (job.progress && !isatty(STDERR_FILENO))),
        bar_(job.progress && !lines_ && !job.verbose),
        total_(total) {}
  // Called from the render loop (start) and the writer's thread (finished).
  void start(size_t done, int frame) {
    std::lock_guard<std::mutex> lock(mutex_);
    draw(done, frame);
  }
  void finished(size_t done, int frame, bool skipped) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (lines_)
      std::cerr << "celfx: frame " << frame << (skipped ? " skipped, already written (" : " done (") << done << "/"
                << total_ << ")" << std::endl;
    else
      draw(done, frame);
  }
  ~Progress() {
    if (bar_) std::cerr << "\n";
  }

 private:
  void draw(size_t done, int frame) {
    if (!bar_) return;
    const int width = 30, filled = int(double(done) / double(total_) * width);
    std::cerr << "\r[" << std::string(size_t(filled), '#') << std::string(size_t(width - filled), ' ') << "] "
              << done << "/" << total_ << " frame " << frame << std::flush;
  }
  std::mutex mutex_;
  bool lines_, bar_;
  size_t total_;
};

// `src` resampled by `scale` with OpenImageIO (its default filter for the
// ratio), onto its bounds scaled outwards.
Image resampled(const Image& src, double scale) {
  const Roi& b = src.bounds();
  const Roi to(int(std::floor(b.x1 * scale)), int(std::floor(b.y1 * scale)), int(std::ceil(b.x2 * scale)),
               int(std::ceil(b.y2 * scale)));
  const int nc = src.nchannels();
  OIIO::ImageSpec in_spec(b.width(), b.height(), nc, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf in(in_spec);
  for (int y = b.y1; y < b.y2; ++y)
    in.set_pixels(OIIO::ROI(0, b.width(), y - b.y1, y - b.y1 + 1, 0, 1, 0, nc), OIIO::TypeDesc::FLOAT,
                  src.cview().pixel(b.x1, y));
  OIIO::ImageSpec out_spec(to.width(), to.height(), nc, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf out(out_spec);
  OIIO::ImageBufAlgo::resize(out, in);
  Image dst(to, nc);
  for (int y = to.y1; y < to.y2; ++y)
    out.get_pixels(OIIO::ROI(0, to.width(), y - to.y1, y - to.y1 + 1, 0, 1, 0, nc), OIIO::TypeDesc::FLOAT,
                   dst.view().pixel(to.x1, y));
  return dst;
}

// At a render scale below 1 (proxy) the input's layers are at full
// resolution: with `keep_inputs` they are resampled to the scale (so a proxy
// render writes the same layers as a full one), else left out.
LayerSet to_layer_set(const Stack& stack, double scale, bool keep_inputs) {
  LayerSet out;
  out.display_window = stack.display_window;
  out.pixel_aspect = stack.pixel_aspect;
  out.metadata = stack.metadata;
  for (const auto& l : stack.layers) {
    const bool from_node =
        std::find(stack.node_outputs.begin(), stack.node_outputs.end(), l->name) != stack.node_outputs.end();
    if (scale != 1.0 && !from_node && !keep_inputs) continue;
    out.layers.push_back(*l);
    if (scale != 1.0 && !from_node) out.layers.back().image = resampled(l->image, scale);
  }
  return out;
}

// What a render needs before its first frame, checked: the input, the frames,
// the output patterns and the node chain.
struct Render {
  std::shared_ptr<FrameReader> input;
  std::vector<int> frames;
  FramePattern out_pattern;
  std::vector<FramePattern> preview_patterns;
  host::PluginCache cache;  // outlives the pipeline (declared first)
  std::unique_ptr<Pipeline> pipeline;
};

// Sets `r` up for `job`; returns the exit status of a failure, or -1.
int prepare(Render& r, const Job& job) {
  std::unique_ptr<FrameReader> reader;
  if (Status s = FrameReader::open(reader, job.input, job.input_colorspace); !s) return fail(s.message());
  r.input = std::move(reader);

  if (!job.frames.empty()) {
    if (Status s = parse_frame_range(r.frames, job.frames); !s) return fail(s.message(), 2);
  } else if (r.input->is_sequence()) {
    r.frames = r.input->frames_on_disk();
  } else {
    r.frames = {1};
  }
  const std::vector<int>& frames = r.frames;
  if (Status s = FramePattern::parse(r.out_pattern, job.output); !s) return fail("-o " + s.message(), 2);
  if (frames.size() > 1 && !r.out_pattern.is_sequence())
    return fail("-o " + job.output + " names one file but " + std::to_string(frames.size()) +
                    " frames are rendered: use a pattern such as out.####.exr",
                2);
  r.preview_patterns.resize(job.previews.size());
  for (size_t i = 0; i < job.previews.size(); ++i) {
    if (Status s = FramePattern::parse(r.preview_patterns[i], job.previews[i].path); !s)
      return fail("--preview " + s.message(), 2);
    if (frames.size() > 1 && !r.preview_patterns[i].is_sequence())
      return fail("--preview " + job.previews[i].path + " names one file for " + std::to_string(frames.size()) +
                      " frames: use a pattern",
                  2);
  }

  if (!job.fx.empty()) {
    scan_plugins(r.cache, job);
    Pipeline::Options opt;
    opt.scale = job.scale;
    opt.threads = job.threads;
    opt.gpu = job.gpu;
    opt.verbose = job.verbose;
    opt.keep_data_window = job.keep_data_window;
    if (!job.node_data_type.empty())
      opt.node_storage = job.node_data_type == "half" ? StorageType::Half : StorageType::Float;
    opt.log = [](const std::string& line) { std::cerr << "celfx: " << line << "\n"; };
    const auto range = r.input->frame_range({frames.front(), frames.back()});
    if (Status s = Pipeline::create(r.pipeline, job, r.cache, r.input,
                                    {std::min(range.first, frames.front()), std::max(range.second, frames.back())},
                                    opt);
        !s)
      return fail(s.message(), s.code() == StatusCode::BadParam ? 2 : 1);
  }
  return -1;
}

// A failure of `frame`, named so (render managers show a task's last line).
Status at_frame(int frame, const Status& s) {
  const std::string tag = "frame " + std::to_string(frame);
  if (s.message().compare(0, tag.size(), tag) == 0) return s;
  return Status::error(tag + ": " + s.message(), s.code());
}

// Renders `frame` into `result` (and its main layer's name).
Status render_frame(Render& r, const Job& job, int frame, LayerSet& result, std::string& main_layer) {
  main_layer = kMainLayer;
  if (r.pipeline) {
    std::shared_ptr<const Stack> stack;
    if (Status s = r.pipeline->evaluate(stack, frame); !s) return at_frame(frame, s);
    if (!stack->has_input)
      std::cerr << "celfx: warning: frame " << frame << ": no input file " << r.input->path(frame)
                << " (the nodes rendered without it)\n";
    result = to_layer_set(*stack, job.scale, job.proxy_layers);
    main_layer = stack->current;
    r.pipeline->forget_far_from(frame);
  } else {
    std::shared_ptr<const LayerSet> set;
    if (Status s = r.input->read(set, frame); !s) return at_frame(frame, s);
    if (!set) return Status::bad_input("frame " + std::to_string(frame) + ": no file " + r.input->path(frame));
    result = *set;
  }
  if (result.layers.empty())
    return Status::bad_input("frame " + std::to_string(frame) + ": nothing to write (no input file " +
                             r.input->path(frame) + " and no node output)");
  return Status::ok();
}

// With --skip-existing: true when every file `frame` writes is already there,
// whole. Temporaries left by a killed render of the frame are deleted first.
bool already_written(const Render& r, const Job& job, int frame) {
  if (!job.skip_existing) return false;
  std::vector<std::string> paths{r.out_pattern.path(frame)};
  for (const auto& p : r.preview_patterns) paths.push_back(p.path(frame));
  bool whole = true;
  for (const std::string& p : paths) {
    remove_stale_temporaries(p);
    whole = whole && written_whole(p);
  }
  return whole;
}

int cmd_process(const Job& job) {
  using clock = std::chrono::steady_clock;
  const auto t_start = clock::now();
  install_stop_handler();
  if (job.threads > 0) {
    // --threads bounds OpenImageIO's and OpenEXR's pools too (reads, zip).
    OIIO::attribute("threads", job.threads);
    OIIO::attribute("exr_threads", job.threads);
  }
  Render r;
  if (int code = prepare(r, job); code >= 0) return code;
  const std::vector<int>& frames = r.frames;
  if (job.shared_work_only) {
    const auto [first, last] = std::minmax_element(frames.begin(), frames.end());
    const std::vector<std::string> work = r.pipeline ? r.pipeline->shared_work() : std::vector<std::string>();
    if (!work.empty())
      if (Status s = r.pipeline->compute_shared_work(*first, *last); !s) return fail(s.message());
    std::cout << "celfx: shared work of frames " << *first << "-" << *last << ": "
              << (work.empty() ? "none (no node declares any)" : "done") << "\n";
    for (const std::string& w : work) std::cout << "celfx:   " << w << "\n";
    return 0;
  }

  OutputOptions out_opt{job.compression, job.data_type};
  Progress progress(job, frames.size());
  // Frame N is written while frame N+1 renders; in submit() itself when the
  // user asks for one thread (or CELFX_NO_WRITE_OVERLAP=1, for A/B timings).
  // Progress is told on the writer's thread, in frame order, once a frame is
  // whole on disk (skipped frames go through it too, to keep that order).
  const char* serial = std::getenv("CELFX_NO_WRITE_OVERLAP");
  FrameWriter writer(job.threads != 1 && !(serial && *serial && std::string(serial) != "0"));
  std::atomic<size_t> done{0};  // counted on the writer's thread
  size_t skipped = 0;
  // Begin Sequence Render before the first frame, End after the last (or
  // a failure), as hosts render a sequence.
  struct Sequence {
    Pipeline* pipeline = nullptr;
    int first = 0, last = 0;
    ~Sequence() {
      if (pipeline) (void)pipeline->end_sequence(first, last);
    }
  } sequence;
  if (r.pipeline && !frames.empty()) {
    const auto [lo, hi] = std::minmax_element(frames.begin(), frames.end());
    if (Status s = r.pipeline->begin_sequence(*lo, *hi); !s) return fail(s.message());
    sequence.first = *lo, sequence.last = *hi;  // members, not a temporary (its destructor would end it)
    sequence.pipeline = r.pipeline.get();
  }
  for (int frame : frames) {
    set_stop_frame(frame);
    if (already_written(r, job, frame)) {
      ++skipped;
      if (Status s = writer.submit(frame, [&, frame] {
            progress.finished(++done, frame, true);
            return Status::ok();
          });
          !s)
        return fail(s.message());
      continue;
    }
    progress.start(done, frame);
    const auto t0 = clock::now();
    auto result = std::make_shared<LayerSet>();
    std::string main_layer;
    if (Status s = render_frame(r, job, frame, *result, main_layer); !s) {
      // The earlier frames still being written first (their 'done' lines,
      // or a failure of theirs, which then is the one reported): the last
      // line names the frame that failed (Farm.FailedTaskNamesTheFrameOnItsLastLine
      // raced on this).
      if (Status w = writer.finish(); !w) return fail(w.message());
      return fail(s.message());
    }
    const std::string path = r.out_pattern.path(frame);
    auto write = [&, result, main_layer, path, frame, t0]() -> Status {
      {
        PhaseTimer timer(Phase::Write);
        if (Status s = write_frame(path, *result, main_layer, out_opt); !s) return at_frame(frame, s);
      }
      for (size_t i = 0; i < job.previews.size(); ++i) {
        const std::string layer = job.previews[i].layer.empty() ? main_layer : job.previews[i].layer;
        if (Status s = write_preview(r.preview_patterns[i].path(frame), *result, layer); !s) return at_frame(frame, s);
      }
      progress.finished(++done, frame, false);
      if (job.verbose)
        std::cerr << "celfx: frame " << frame << " -> " << path << " ("
                  << std::chrono::duration<double, std::milli>(clock::now() - t0).count() << " ms)\n";
      return Status::ok();
    };
    if (Status s = writer.submit(frame, std::move(write)); !s) return fail(s.message());
  }
  if (Status s = writer.finish(); !s) return fail(s.message());
  if (sequence.pipeline) {
    sequence.pipeline = nullptr;
    if (Status s = r.pipeline->end_sequence(sequence.first, sequence.last); !s) return fail(s.message());
  }
  const double secs = std::chrono::duration<double>(clock::now() - t_start).count();
  std::cout << "celfx: wrote " << frames.size() - skipped << " frame" << (frames.size() - skipped != 1 ? "s" : "")
            << " to " << job.output;
  for (const auto& p : job.previews) std::cout << ", preview " << p.path;
  if (skipped) std::cout << " (" << skipped << " already written, skipped)";
  std::cout << " in " << std::fixed << std::setprecision(2) << secs << " s\n";
  if (job.verbose) {
    // Per frame, summed over threads (bench/ parses this line).
    auto ms = [&](int64_t ns) { return double(ns) / 1e6 / double(std::max<size_t>(1, frames.size())); };
    std::cerr << std::fixed << std::setprecision(2) << "celfx: per frame: read " << ms(phase_ns(Phase::Read).load())
              << " ms, colour " << ms(phase_ns(Phase::Colour).load()) << " ms, host copies "
              << ms(host::copy_nanoseconds()) << " ms, render " << ms(phase_ns(Phase::Render).load())
              << " ms, write " << ms(phase_ns(Phase::Write).load()) << " ms, total " << secs * 1000.0 / double(frames.size())
              << " ms\n";
  }
  return 0;
}

// A single file the job reads must exist now: the bundle would fail on every
// task otherwise. (Sequences were checked when opened.)
int check_exists(const std::string& what, const std::string& path) {
  FramePattern p;
  std::error_code ec;
  if (FramePattern::parse(p, path).is_ok() && !p.is_sequence() && !fs::is_regular_file(path, ec))
    return fail(what + " " + path + " does not exist");
  return -1;
}

// The plugin folders a task searches, as the bundle's parameters: --plugin-path,
// $OFX_PLUGIN_PATH and the bundles beside this executable, as found here.
std::vector<std::string> plugin_dirs(const Job& job) {
  std::vector<std::string> dirs;
  if (job.fx.empty()) return dirs;
  auto add = [&](const std::string& d) {
    std::error_code ec;
    if (d.empty() || !fs::is_directory(d, ec)) return;
    const std::string abs = fs::absolute(d).lexically_normal().string();
    if (std::find(dirs.begin(), dirs.end(), abs) == dirs.end()) dirs.push_back(abs);
  };
  for (const auto& d : job.plugin_paths) add(d);
  if (const char* env = std::getenv("OFX_PLUGIN_PATH")) {
    std::stringstream ss(env);
    for (std::string d; std::getline(ss, d, ':');) add(d);
  }
  add(bundles_beside_executable());
  return dirs;
}

// celfx job: checks the command line as a render would, times its first
// frame (for the chunk size) and writes the job bundle.
int cmd_job(const Job& job) {
  if (int code = check_exists("input", job.input); code >= 0) return code;
  for (const FxSpec& fx : job.fx)
    for (const ClipSpec& c : fx.clips)
      if (int code = check_exists("--clip " + c.clip, c.path); code >= 0) return code;
  std::error_code ec;
  const fs::path out_dir = fs::absolute(job.output).parent_path();
  if (!fs::is_directory(out_dir, ec))
    return fail("-o " + job.output + ": the folder " + out_dir.string() + " does not exist");
  Render r;
  if (int code = prepare(r, job); code >= 0) return code;

  BundleSpec spec;
  spec.frames = r.frames;
  std::sort(spec.frames.begin(), spec.frames.end());
  spec.frames.erase(std::unique(spec.frames.begin(), spec.frames.end()), spec.frames.end());
  spec.celfx = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec) return fail("cannot find this celfx's own path (/proc/self/exe): " + ec.message());
  spec.plugin_dirs = plugin_dirs(job);
  if (r.pipeline) spec.shared_work = r.pipeline->shared_work();
  double frame_seconds = 0;
  spec.chunk_size = job.chunk_size;
  if (spec.chunk_size == 0) {
    // About a minute per task at the speed of the first frame here.
    const auto t0 = std::chrono::steady_clock::now();
    LayerSet result;
    std::string main_layer;
    if (Status s = render_frame(r, job, spec.frames.front(), result, main_layer); !s) return fail(s.message());
    frame_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double per_task = double(spec.task_seconds) / std::max(frame_seconds, 1e-3);
    spec.chunk_size = int(std::clamp(per_task, 1.0, double(spec.frames.size())));
  }
  if (Status s = write_openjd_bundle(job, spec); !s)
    return fail(s.message(), s.code() == StatusCode::BadParam ? 2 : 1);
  const fs::path dir = fs::absolute(job.openjd_dir).lexically_normal();
  std::cout << "celfx: wrote the job bundle " << dir.string() << ": " << spec.frames.size() << " frame"
            << (spec.frames.size() > 1 ? "s" : "") << " in tasks of " << spec.chunk_size;
  if (frame_seconds > 0)
    std::cout << " (" << std::fixed << std::setprecision(2) << frame_seconds << " s for frame " << spec.frames.front()
              << " here)";
  std::cout << "\ncelfx: run it here with: openjd run " << (dir / "template.yaml").string() << " -p file://"
            << (dir / "run_parameters.yaml").string() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    Job job;
    if (Status s = parse_command_line(job, std::vector<std::string>(argv + 1, argv + argc)); !s)
      return fail(s.message(), 2);
    switch (job.mode) {
      case Job::Mode::Help: std::cout << usage(); return 0;
      case Job::Mode::Version: std::cout << "celfx " << CELFX_VERSION << "\n"; return 0;
      case Job::Mode::List:
      case Job::Mode::Info: {
        host::PluginCache cache;
        scan_plugins(cache, job);
        return job.mode == Job::Mode::List ? cmd_list(cache) : cmd_info(cache, job.info_id);
      }
      case Job::Mode::Process: return cmd_process(job);
      case Job::Mode::Job: return cmd_job(job);
    }
  } catch (const std::exception& e) {
    return fail(std::string("internal error: ") + e.what());
  }
  return 1;
}
