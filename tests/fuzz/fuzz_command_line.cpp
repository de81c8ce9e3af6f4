// SPDX-License-Identifier: Apache-2.0
// The celfx command line as a whole: argv from the input (arguments
// separated by NUL bytes), parsed as main() parses it, then every check
// main() makes before it reads or writes a file: the --frames range, the
// input, output, preview and --clip patterns, and each node's name=value
// assignments (against fuzz_descriptor.h, standing for whatever plugin the
// --fx names, since loading bundles per input would be far too slow). Nothing
// here touches the file system. An accepted job must be one main() can act
// on: a process job has an input and one output, option values within the
// ranges the usage text gives.
#include <cstdint>
#include <string>
#include <vector>

#include "core/io/sequence.h"
#include "fuzz_bytes.h"
#include "fuzz_descriptor.h"
#include "ofx_support/runner/command_line.h"
#include "ofx_support/runner/param_text.h"
#include "ofx_support/runner/pipeline.h"

using celfx::runner::Job;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> args;
  if (!text.empty()) args = celfx::fuzz::split_bytes(text, '\0');

  Job job;
  const celfx::Status s = celfx::runner::parse_command_line(job, args);
  if (!s) {
    CELFX_FUZZ_CHECK(!s.message().empty(), text);
    return 0;
  }
  if (job.mode != Job::Mode::Process) {
    if (job.mode == Job::Mode::Info) CELFX_FUZZ_CHECK(!args.empty(), text);
    return 0;
  }
  CELFX_FUZZ_CHECK(!job.input.empty() && !job.output.empty(), text);
  CELFX_FUZZ_CHECK(job.scale > 0 && job.scale <= 1, text);
  CELFX_FUZZ_CHECK(job.threads >= 0 && job.threads <= 1024, text);
  CELFX_FUZZ_CHECK(job.data_type.empty() || job.data_type == "half" || job.data_type == "float", text);

  std::vector<int> frames;
  if (!job.frames.empty()) (void)celfx::parse_frame_range(frames, job.frames);
  celfx::FramePattern pattern;
  (void)celfx::FramePattern::parse(pattern, job.input);
  (void)celfx::FramePattern::parse(pattern, job.output);
  for (const auto& p : job.previews) (void)celfx::FramePattern::parse(pattern, p.path);
  for (const auto& fx : job.fx) {
    for (const auto& c : fx.clips) {
      CELFX_FUZZ_CHECK(!c.clip.empty() && !c.path.empty(), text);
      (void)celfx::FramePattern::parse(pattern, c.path);
    }
    for (const auto& a : fx.assignments) {
      celfx::runner::ParamAssignment pa;
      (void)celfx::runner::parse_assignment(pa, a, celfx::fuzz::fuzz_descriptor(), fx.plugin_id);
    }
    // A node's output-layer declaration ("name:R,G,B,A;N:X,Y,Z:float") is
    // text too, written by whoever wrote the plugin: the id stands for it.
    for (const auto& l : celfx::runner::parse_output_layers(fx.plugin_id))
      CELFX_FUZZ_CHECK(!l.name.empty() && !l.channels.empty() && l.channels.size() <= 4, text);
  }
  return 0;
}
