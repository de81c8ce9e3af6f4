// SPDX-License-Identifier: Apache-2.0
#pragma once
// The celfx command line, parsed into a Job. Processing follows oiiotool's
// shape: an input, then nodes applied in order, then an output:
//
//   celfx INPUT [--frames A-B] --fx ID [name=value ...] [--clip Clip=FILE[:layer]]
//         [--fx ...] -o OUTPUT [--preview [LAYER=]PNG] [--threads N] [-v] ...
//   celfx list
//   celfx info ID
//   celfx job --openjd DIR [--chunk-size N] INPUT ... -o OUTPUT   (a farm job bundle)

#include <string>
#include <vector>

#include "core/status.h"

namespace celfx::runner {

struct ClipSpec {
  std::string clip;   ///< the node's clip name, e.g. "Background"
  std::string path;   ///< file or frame pattern
  std::string layer;  ///< layer of that file; empty = its main layer
};

struct FxSpec {
  std::string plugin_id;
  std::vector<std::string> assignments;  ///< "name=value" as typed
  std::vector<ClipSpec> clips;
};

struct PreviewSpec {
  std::string layer;  ///< empty = the last node's main output
  std::string path;   ///< PNG path or pattern
};

struct Job {
  enum class Mode { Process, List, Info, Help, Version, Job };
  Mode mode = Mode::Process;
  std::string info_id;

  std::string input, output, frames;
  std::vector<FxSpec> fx;
  std::vector<PreviewSpec> previews;
  std::vector<std::string> plugin_paths;  ///< searched before OFX_PLUGIN_PATH
  std::string input_colorspace;           ///< overrides the guess from the file
  std::string compression = "zip";
  std::string data_type;                  ///< "half", "float" or "" (inputs keep theirs, outputs as declared)
  std::string node_data_type;             ///< "half", "float" or "": node outputs only
  double scale = 1.0;                     ///< render scale (proxy)
  bool proxy_layers = true;               ///< at scale < 1, write the input layers resampled
  bool keep_data_window = false;          ///< node outputs over their whole region of definition
  int threads = 0;
  bool verbose = false;
  bool gpu = false;
  bool progress = true;
  bool progress_lines = false;  ///< one line per frame even on a TTY (render managers parse them)
  bool skip_existing = false;   ///< leave frames whose output exists and reads back whole
  bool shared_work_only = false;  ///< only the nodes' work shared by every frame (a farm job's first step)

  // celfx job: write an Open Job Description bundle instead of rendering.
  std::string openjd_dir;
  int chunk_size = 0;  ///< frames per task; 0: sized from a timed first frame
};

/// Parses `args` (without the program name). Errors name the argument.
Status parse_command_line(Job& dst, const std::vector<std::string>& args);

/// The usage text printed by --help.
std::string usage();

}  // namespace celfx::runner
