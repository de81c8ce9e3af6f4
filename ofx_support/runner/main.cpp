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
#include <sstream>

#include "core/effect/effect.h"
#include "core/io/sequence.h"
#include "ofx_support/host/host.h"
#include "ofx_support/runner/command_line.h"
#include "ofx_support/runner/frame_writer.h"
#include "ofx_support/runner/inputs.h"
#include "ofx_support/runner/output.h"
#include "ofx_support/runner/param_text.h"
#include "ofx_support/runner/pipeline.h"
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
  if (const host::ParamInfo* spec = d.find_param(kOutputLayersSpecParam))
    layers = parse_output_layers(spec->default_string);
  if (layers.empty()) layers.push_back({kMainLayer, {"R", "G", "B", "A"}});
  for (const auto& l : layers) {
    std::cout << "  " << l.name << " (";
    for (size_t i = 0; i < l.channels.size(); ++i) std::cout << (i ? "," : "") << l.channels[i];
    std::cout << ")\n";
  }
  return 0;
}

class ProgressBar {
 public:
  ProgressBar(bool enabled, size_t total) : enabled_(enabled && isatty(STDERR_FILENO)), total_(total) {}
  void update(size_t done, int frame) {
    if (!enabled_) return;
    const int width = 30, filled = int(double(done) / double(total_) * width);
    std::cerr << "\r[" << std::string(size_t(filled), '#') << std::string(size_t(width - filled), ' ') << "] "
              << done << "/" << total_ << " frame " << frame << std::flush;
  }
  ~ProgressBar() {
    if (enabled_) std::cerr << "\n";
  }

 private:
  bool enabled_;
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

int cmd_process(const Job& job) {
  using clock = std::chrono::steady_clock;
  const auto t_start = clock::now();
  if (job.threads > 0) {
    // --threads bounds OpenImageIO's and OpenEXR's pools too (reads, zip).
    OIIO::attribute("threads", job.threads);
    OIIO::attribute("exr_threads", job.threads);
  }
  std::unique_ptr<FrameReader> reader;
  if (Status s = FrameReader::open(reader, job.input, job.input_colorspace); !s) return fail(s.message());
  std::shared_ptr<FrameReader> input(std::move(reader));

  std::vector<int> frames;
  if (!job.frames.empty()) {
    if (Status s = parse_frame_range(frames, job.frames); !s) return fail(s.message(), 2);
  } else if (input->is_sequence()) {
    frames = input->frames_on_disk();
  } else {
    frames = {1};
  }
  FramePattern out_pattern;
  if (Status s = FramePattern::parse(out_pattern, job.output); !s) return fail("-o " + s.message(), 2);
  if (frames.size() > 1 && !out_pattern.is_sequence())
    return fail("-o " + job.output + " names one file but " + std::to_string(frames.size()) +
                    " frames are rendered: use a pattern such as out.####.exr",
                2);
  std::vector<FramePattern> preview_patterns(job.previews.size());
  for (size_t i = 0; i < job.previews.size(); ++i) {
    if (Status s = FramePattern::parse(preview_patterns[i], job.previews[i].path); !s)
      return fail("--preview " + s.message(), 2);
    if (frames.size() > 1 && !preview_patterns[i].is_sequence())
      return fail("--preview " + job.previews[i].path + " names one file for " + std::to_string(frames.size()) +
                      " frames: use a pattern",
                  2);
  }

  host::PluginCache cache;
  std::unique_ptr<Pipeline> pipeline;
  if (!job.fx.empty()) {
    scan_plugins(cache, job);
    Pipeline::Options opt;
    opt.scale = job.scale;
    opt.threads = job.threads;
    opt.gpu = job.gpu;
    opt.verbose = job.verbose;
    if (!job.node_data_type.empty())
      opt.node_storage = job.node_data_type == "half" ? StorageType::Half : StorageType::Float;
    opt.log = [](const std::string& line) { std::cerr << "celfx: " << line << "\n"; };
    const auto range = input->frame_range({frames.front(), frames.back()});
    if (Status s = Pipeline::create(pipeline, job, cache, input, {std::min(range.first, frames.front()),
                                                                  std::max(range.second, frames.back())},
                                    opt);
        !s)
      return fail(s.message(), s.code() == StatusCode::BadParam ? 2 : 1);
  }

  OutputOptions out_opt{job.compression, job.data_type};
  ProgressBar bar(job.progress && !job.verbose, frames.size());
  std::atomic<size_t> done{0};
  // Frame N is written while frame N+1 renders; in submit() itself when the
  // user asks for one thread (or CELFX_NO_WRITE_OVERLAP=1, for A/B timings).
  const char* serial = std::getenv("CELFX_NO_WRITE_OVERLAP");
  FrameWriter writer(job.threads != 1 && !(serial && *serial && std::string(serial) != "0"), [&](int) { ++done; });
  for (int frame : frames) {
    bar.update(done, frame);
    const auto t0 = clock::now();
    auto result = std::make_shared<LayerSet>();
    std::string main_layer = kMainLayer;
    if (pipeline) {
      std::shared_ptr<const Stack> stack;
      if (Status s = pipeline->evaluate(stack, frame); !s) return fail(s.message());
      if (!stack->has_input)
        std::cerr << "celfx: warning: frame " << frame << ": no input file " << input->path(frame)
                  << " (the nodes rendered without it)\n";
      *result = to_layer_set(*stack, job.scale, job.proxy_layers);
      main_layer = stack->current;
      pipeline->forget_far_from(frame);
    } else {
      std::shared_ptr<const LayerSet> set;
      if (Status s = input->read(set, frame); !s) return fail(s.message());
      if (!set) return fail("frame " + std::to_string(frame) + ": no file " + input->path(frame));
      *result = *set;
    }
    if (result->layers.empty())
      return fail("frame " + std::to_string(frame) + ": nothing to write (no input file " + input->path(frame) +
                  " and no node output)");
    const std::string path = out_pattern.path(frame);
    auto write = [&, result, main_layer, path, frame, t0]() -> Status {
      {
        PhaseTimer timer(Phase::Write);
        if (Status s = write_frame(path, *result, main_layer, out_opt); !s) return s;
      }
      for (size_t i = 0; i < job.previews.size(); ++i) {
        const std::string layer = job.previews[i].layer.empty() ? main_layer : job.previews[i].layer;
        if (Status s = write_preview(preview_patterns[i].path(frame), *result, layer); !s) return s;
      }
      if (job.verbose)
        std::cerr << "celfx: frame " << frame << " -> " << path << " ("
                  << std::chrono::duration<double, std::milli>(clock::now() - t0).count() << " ms)\n";
      return Status::ok();
    };
    if (Status s = writer.submit(frame, std::move(write)); !s) return fail(s.message());
  }
  if (Status s = writer.finish(); !s) return fail(s.message());
  bar.update(done, frames.back());
  const double secs = std::chrono::duration<double>(clock::now() - t_start).count();
  std::cout << "celfx: wrote " << frames.size() << " frame" << (frames.size() > 1 ? "s" : "") << " to "
            << job.output;
  for (const auto& p : job.previews) std::cout << ", preview " << p.path;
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
    }
  } catch (const std::exception& e) {
    return fail(std::string("internal error: ") + e.what());
  }
  return 1;
}
