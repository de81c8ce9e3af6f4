// SPDX-License-Identifier: Apache-2.0
#include "ofx_support/runner/command_line.h"

#include <cmath>
#include <cstdlib>

#include "core/io/number_text.h"

namespace celfx::runner {
namespace {

bool parse_int(const std::string& s, int& out) {
  char* end = nullptr;
  long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0') return false;
  out = int(v);
  return true;
}

bool parse_double(const std::string& s, double& out) {
  const std::optional<double> v = parse_number(s);
  if (v) out = *v;
  return v.has_value();
}

Status parse_clip(ClipSpec& dst, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    return Status::bad_param("--clip expects Clip=FILE[:layer], got '" + text + "'");
  dst.clip = text.substr(0, eq);
  dst.path = text.substr(eq + 1);
  // A ':' after the file's extension selects a layer ("bg.exr:plate").
  const auto colon = dst.path.rfind(':');
  const auto dot = dst.path.rfind('.');
  if (colon != std::string::npos && dot != std::string::npos && colon > dot) {
    dst.layer = dst.path.substr(colon + 1);
    dst.path = dst.path.substr(0, colon);
  }
  return Status::ok();
}

}  // namespace

std::string usage() {
  return R"(celfx - run celfx OpenFX nodes on multi-layer images, like oiiotool

Usage:
  celfx list                         list the plugins found (identifier first)
  celfx info PLUGIN_ID               clips, parameters and output layers of a plugin
  celfx INPUT [options] [--fx PLUGIN_ID [name=value ...] [--clip Clip=FILE[:layer]] ...] -o OUTPUT
  celfx job --openjd DIR [--chunk-size N] INPUT ... -o OUTPUT
                                     write an Open Job Description job bundle
                                     (DIR/template.yaml) that renders that
                                     command line on a farm, instead of rendering

INPUT and OUTPUT may be frame sequences: name.####.exr, name.%04d.exr, name.@@@@.exr.
Each --fx node reads, for each of its clips, the layer named like the clip (else
the main RGBA; Source takes the previous node's main output) and adds its output
layers to the frame. Without --fx, every layer is copied.

Values:   name=1.5   name=0.3,0.8 (2D/3D/colour)   name=Label or index (choice)
          name=true  keyframes: 'name=0.3,0.8@1;0.5,0.9@24' (linear in between)

Options:
  -o FILE              output (EXR: every layer; PNG/JPEG: the main layer only)
  --frames A-B         frames to render (default: every frame of INPUT on disk)
  --fx PLUGIN_ID       apply a node; name=value arguments that follow set its parameters
  --clip Clip=FILE[:layer]  feed the last --fx node's clip from another file
  --preview [LAYER=]PNG  also write a PNG of LAYER through the OCIO display transform
  --colorspace NAME    colour space of INPUT (default: from the file; 8-bit = sRGB)
  --compression C      EXR compression: zip (default), zips, piz, dwaa, none, ...
  -d half|float        store every layer as half or float (default: inputs keep
                       theirs, node outputs as each node declares: half for
                       colour and mattes, float for geometric data)
  --node-type half|float  store node outputs so, inputs keeping theirs
  --scale S            render scale (proxy), e.g. 0.5: node outputs and the input's
                       layers, resampled (OpenImageIO), as a full render writes them
  --no-proxy-layers    with --scale: node outputs only
  --keep-data-window   write node outputs over their whole region of definition
                       (default: over the pixels they cover, zero borders
                       trimmed; EXR reads zero outside the data window)
  --threads N          threads per node and for file compression (default: all cores)
  --gpu                use the GPU path of nodes that have one
  --plugin-path DIR    search DIR for .ofx.bundle before OFX_PLUGIN_PATH
  --no-progress        no progress bar (nor lines, unless --progress-lines)
  --progress-lines     one line per frame, 'celfx: frame N done (k/n)' (the
                       default, instead of the bar, when stderr is not a terminal)
  --skip-existing      do not render a frame whose output exists and reads back
                       whole (resuming a stopped render)
  --shared-work-only   only the work the nodes share between the frames (a
                       simulation cache), once for all of them; writes no frame
  --openjd DIR         (celfx job) the bundle's folder, created if needed
  --chunk-size N       (celfx job) frames per task (default: about a minute's
                       worth, from a timed render of the first frame)
  -v                   verbose: timings and every plugin message
  -h, --help           this text;  --version  the version
)";
}

Status parse_command_line(Job& dst, const std::vector<std::string>& args) {
  dst = Job();
  if (args.empty()) {
    dst.mode = Job::Mode::Help;
    return Status::ok();
  }
  size_t i = 0;
  auto need_value = [&](const std::string& opt) -> Status {
    if (i + 1 >= args.size()) return Status::bad_param(opt + " expects a value");
    return Status::ok();
  };
  for (; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      dst.mode = Job::Mode::Help;
      return Status::ok();
    } else if (a == "--version") {
      dst.mode = Job::Mode::Version;
      return Status::ok();
    } else if (a == "-v") {
      dst.verbose = true;
    } else if (a == "--gpu") {
      dst.gpu = true;
    } else if (a == "--proxy-layers") {
      dst.proxy_layers = true;  // the default; kept for scripts that say it
    } else if (a == "--no-proxy-layers") {
      dst.proxy_layers = false;
    } else if (a == "--keep-data-window") {
      dst.keep_data_window = true;
    } else if (a == "--no-progress") {
      dst.progress = false;
    } else if (a == "--progress-lines") {
      dst.progress_lines = true;
    } else if (a == "--skip-existing") {
      dst.skip_existing = true;
    } else if (a == "--shared-work-only") {
      dst.shared_work_only = true;
    } else if (a == "-o" || a == "--frames" || a == "--fx" || a == "--clip" || a == "--preview" ||
               a == "--colorspace" || a == "--compression" || a == "-d" || a == "--node-type" || a == "--scale" || a == "--threads" ||
               a == "--plugin-path" || a == "--openjd" || a == "--chunk-size") {
      if (Status s = need_value(a); !s) return s;
      const std::string& v = args[++i];
      if (a == "-o") {
        if (!dst.output.empty()) return Status::bad_param("-o given twice");
        dst.output = v;
      } else if (a == "--frames") {
        dst.frames = v;
      } else if (a == "--fx") {
        dst.fx.push_back(FxSpec{v, {}, {}});
      } else if (a == "--clip") {
        if (dst.fx.empty()) return Status::bad_param("--clip " + v + " must follow the --fx node it feeds");
        ClipSpec c;
        if (Status s = parse_clip(c, v); !s) return s;
        dst.fx.back().clips.push_back(c);
      } else if (a == "--preview") {
        PreviewSpec p;
        const auto eq = v.find('=');
        if (eq != std::string::npos) {
          p.layer = v.substr(0, eq);
          p.path = v.substr(eq + 1);
        } else {
          p.path = v;
        }
        dst.previews.push_back(p);
      } else if (a == "--colorspace") {
        dst.input_colorspace = v;
      } else if (a == "--compression") {
        dst.compression = v;
      } else if (a == "-d") {
        if (v != "half" && v != "float") return Status::bad_param("-d expects half or float, got '" + v + "'");
        dst.data_type = v;
      } else if (a == "--node-type") {
        if (v != "half" && v != "float") return Status::bad_param("--node-type expects half or float, got '" + v + "'");
        dst.node_data_type = v;
      } else if (a == "--scale") {
        if (!parse_double(v, dst.scale) || dst.scale <= 0 || dst.scale > 1)
          return Status::bad_param("--scale expects a number in (0, 1], got '" + v + "'");
      } else if (a == "--threads") {
        if (!parse_int(v, dst.threads) || dst.threads < 1 || dst.threads > 1024)
          return Status::bad_param("--threads expects a whole number from 1 to 1024, got '" + v + "'");
      } else if (a == "--plugin-path") {
        dst.plugin_paths.push_back(v);
      } else if (a == "--openjd") {
        if (v.empty()) return Status::bad_param("--openjd expects a folder");
        dst.openjd_dir = v;
      } else if (a == "--chunk-size") {
        if (!parse_int(v, dst.chunk_size) || dst.chunk_size < 1)
          return Status::bad_param("--chunk-size expects a whole number of frames, 1 or more, got '" + v + "'");
      }
    } else if (a.size() > 1 && a[0] == '-' && a.find('=') == std::string::npos) {
      return Status::bad_param("unknown option '" + a + "' (see celfx --help)");
    } else if (!dst.fx.empty() && a.find('=') != std::string::npos && a[0] != '=') {
      dst.fx.back().assignments.push_back(a);
    } else if (dst.mode == Job::Mode::Process && dst.input.empty() && dst.fx.empty() && a == "list") {
      dst.mode = Job::Mode::List;
    } else if (dst.mode == Job::Mode::Process && dst.input.empty() && dst.fx.empty() && a == "job") {
      dst.mode = Job::Mode::Job;
    } else if (dst.mode == Job::Mode::Process && dst.input.empty() && dst.fx.empty() && a == "info") {
      if (i + 1 >= args.size()) return Status::bad_param("info expects a plugin identifier");
      dst.mode = Job::Mode::Info;
      dst.info_id = args[++i];
    } else if ((dst.mode == Job::Mode::Process || dst.mode == Job::Mode::Job) && dst.input.empty() &&
               dst.fx.empty()) {
      dst.input = a;
    } else {
      return Status::bad_param("unexpected argument '" + a + "'" +
                               (dst.fx.empty() ? "" : " (parameters are written name=value)"));
    }
  }
  if (dst.mode == Job::Mode::Process || dst.mode == Job::Mode::Job) {
    if (dst.input.empty()) return Status::bad_param("no input file given (see celfx --help)");
    if (dst.output.empty()) return Status::bad_param("no output given: add -o OUTPUT");
  }
  if (dst.mode == Job::Mode::Job && dst.openjd_dir.empty())
    return Status::bad_param("celfx job expects --openjd DIR (the job bundle's folder)");
  if (dst.mode != Job::Mode::Job && (!dst.openjd_dir.empty() || dst.chunk_size != 0))
    return Status::bad_param("--openjd and --chunk-size belong to 'celfx job' (celfx job --openjd DIR ...)");
  return Status::ok();
}

}  // namespace celfx::runner
