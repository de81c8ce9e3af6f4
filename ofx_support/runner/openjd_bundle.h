// SPDX-License-Identifier: Apache-2.0
#pragma once
// `celfx job --openjd DIR`: the command line as an Open Job Description job
// bundle (jobtemplate-2023-09) a render manager schedules, or `openjd run`
// runs locally:
//
//   DIR/template.yaml          a step Render, whose tasks are chunks of
//                              frames (CHUNK[INT], TASK_CHUNKING extension);
//                              each task runs this celfx with
//                              --frames <chunk> --skip-existing --progress-lines;
//                              before it, when a node has work shared by many
//                              frames, a step SharedWork (one task:
//                              --shared-work-only over every frame) that
//                              Render depends on
//   DIR/parameter_values.yaml  the values of this command line, in the job
//                              bundle layout (parameterValues: [{name, value}])
//   DIR/run_parameters.yaml    the same values as a plain mapping, the form
//                              `openjd run -p file://...` reads
//
// Every path is a job parameter (type PATH, data flow IN for inputs, OUT for
// outputs, NONE for the executable and plugin folders), so a render manager's
// path mapping and job attachments act on them. A frame sequence is its folder
// (PATH, DIRECTORY) plus its file name pattern (STRING); a single file is one
// PATH, FILE.

#include <string>
#include <vector>

#include "core/status.h"
#include "ofx_support/runner/command_line.h"

namespace celfx::runner {

struct BundleSpec {
  std::vector<int> frames;               ///< every frame of the job, ascending
  int chunk_size = 1;                    ///< frames per task (the default; a job parameter)
  int task_seconds = 60;                 ///< target task length, for render managers that adapt chunks
  std::string celfx;                     ///< absolute path of the celfx the tasks run
  std::vector<std::string> plugin_dirs;  ///< folders searched for bundles, absolute
  /// Work the nodes share between frames (Pipeline::shared_work()); when
  /// there is some, a SharedWork step does it once before Render.
  std::vector<std::string> shared_work;
};

/// The frames as an OpenJD integer range expression: runs of consecutive
/// frames as "A-B", joined by commas ("1-8,10,12-13").
std::string openjd_range(const std::vector<int>& frames);

/// Writes the bundle for `job` (its openjd_dir) from `spec`. Fails, writing
/// nothing, when an argument cannot be carried into a template (text with
/// "{{", which OpenJD would read as an expression).
Status write_openjd_bundle(const Job& job, const BundleSpec& spec);

}  // namespace celfx::runner
