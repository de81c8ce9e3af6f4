// SPDX-License-Identifier: Apache-2.0
#include "ofx_support/runner/openjd_bundle.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/json_text.h"
#include "core/io/sequence.h"

namespace celfx::runner {
namespace fs = std::filesystem;
namespace {

// The task's script. "$@" is the celfx command line (the action's arguments,
// so nothing is re-quoted by a shell). celfx prints one line per frame,
// "celfx: frame N done (k/n)"; the copy of its output adds the
// "openjd_progress: P" line render managers running OpenJD read. exec: the
// task's process is celfx itself, so a cancel's SIGTERM reaches it (it then
// deletes the frame it was writing and names it on its last line).
constexpr const char* kTaskScript = R"(#!/usr/bin/env bash
set -u
progress() {
  local done_re='\(([0-9]+)/([0-9]+)\)$'
  while IFS= read -r line; do
    printf '%s\n' "$line"
    if [[ $line =~ $done_re ]]; then
      printf 'openjd_progress: %d\n' $(( 100 * BASH_REMATCH[1] / BASH_REMATCH[2] ))
    fi
  done
}
exec "$@" > >(progress) 2>&1
)";

// A YAML double-quoted scalar (JSON's escapes are YAML's).
std::string quoted(const std::string& s) { return json_quoted(s); }

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

struct Param {
  std::string name, type, object_type, data_flow, description, value;
  bool is_int = false;
  int min_value = 0;
};

// Collects the job parameters and the task's arguments.
class TemplateBuilder {
 public:
  /// A literal argument; OpenJD would read "{{" in it as an expression.
  Status literal(const std::string& arg) {
    if (arg.find("{{") != std::string::npos)
      return Status::bad_param("'" + arg + "' holds '{{', which a job template reads as an expression");
    args_.push_back(arg);
    return Status::ok();
  }
  void expression(const std::string& arg) { args_.push_back(arg); }

  /// A path as job parameters named after `base`; returns the task's text.
  std::string path(const std::string& base, const std::string& text, const char* data_flow, const std::string& what) {
    FramePattern pattern;
    const bool sequence = FramePattern::parse(pattern, text).is_ok() && pattern.is_sequence();
    const fs::path abs = fs::absolute(text).lexically_normal();
    if (!sequence) {
      params_.push_back({base, "PATH", "FILE", data_flow, what, abs.string()});
      return "{{Param." + base + "}}";
    }
    params_.push_back({base + "Dir", "PATH", "DIRECTORY", data_flow, "folder of " + what, abs.parent_path().string()});
    params_.push_back({base + "File", "STRING", "", "", "file name pattern of " + what, abs.filename().string()});
    return "{{Param." + base + "Dir}}/{{Param." + base + "File}}";
  }
  void folder(const std::string& name, const std::string& dir, const std::string& what) {
    params_.push_back({name, "PATH", "DIRECTORY", "NONE", what, fs::absolute(dir).lexically_normal().string()});
  }
  void file(const std::string& name, const std::string& file, const std::string& what) {
    params_.push_back({name, "PATH", "FILE", "NONE", what, file});
  }
  void string(const std::string& name, const std::string& value, const std::string& what) {
    params_.push_back({name, "STRING", "", "", what, value});
  }
  void integer(const std::string& name, int value, int min_value, const std::string& what) {
    Param p{name, "INT", "", "", what, std::to_string(value)};
    p.is_int = true;
    p.min_value = min_value;
    params_.push_back(p);
  }

  const std::vector<Param>& params() const { return params_; }
  const std::vector<std::string>& args() const { return args_; }

 private:
  std::vector<Param> params_;
  std::vector<std::string> args_;
};

// A clip or node name as part of a parameter name (OpenJD: [A-Za-z_][A-Za-z0-9_]*).
std::string identifier(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out += std::isalnum(c) ? char(c) : '_';
  return out;
}

Status build(TemplateBuilder& b, const Job& job, const BundleSpec& spec) {
  b.file("Celfx", spec.celfx, "the celfx executable each task runs");
  b.string("Frames", openjd_range(spec.frames), "frames to render (an OpenJD range: 1-100, 1-10,20-30)");
  b.integer("ChunkSize", spec.chunk_size, 1, "frames per task");
  b.integer("TaskSeconds", spec.task_seconds, 0,
            "target seconds per task, for render managers that resize chunks (0: keep ChunkSize)");

  b.expression("{{Task.File.Render}}");
  b.expression("{{Param.Celfx}}");
  for (size_t i = 0; i < spec.plugin_dirs.size(); ++i) {
    const std::string name = "PluginDir" + std::to_string(i + 1);
    b.folder(name, spec.plugin_dirs[i], "a folder of OFX bundles (.ofx.bundle)");
    b.expression("--plugin-path");
    b.expression("{{Param." + name + "}}");
  }
  b.expression(b.path("Input", job.input, "IN", "the input"));
  b.expression("--frames");
  b.expression("{{Task.Param.Frame}}");
  b.expression("--skip-existing");
  b.expression("--progress-lines");
  auto option = [&](const std::string& opt, const std::string& value) -> Status {
    if (Status s = b.literal(opt); !s) return s;
    return b.literal(value);
  };
  if (!job.input_colorspace.empty())
    if (Status s = option("--colorspace", job.input_colorspace); !s) return s;
  if (Status s = option("--compression", job.compression); !s) return s;
  if (!job.data_type.empty())
    if (Status s = option("-d", job.data_type); !s) return s;
  if (!job.node_data_type.empty())
    if (Status s = option("--node-type", job.node_data_type); !s) return s;
  if (job.scale != 1.0)
    if (Status s = option("--scale", number_text(job.scale)); !s) return s;
  if (!job.proxy_layers) b.expression("--no-proxy-layers");
  if (job.threads > 0)
    if (Status s = option("--threads", std::to_string(job.threads)); !s) return s;
  if (job.gpu) b.expression("--gpu");
  if (job.verbose) b.expression("-v");
  for (size_t n = 0; n < job.fx.size(); ++n) {
    const FxSpec& fx = job.fx[n];
    if (Status s = option("--fx", fx.plugin_id); !s) return s;
    for (const std::string& a : fx.assignments)
      if (Status s = b.literal(a); !s) return s;
    for (const ClipSpec& c : fx.clips) {
      if (c.clip.find("{{") != std::string::npos || c.layer.find("{{") != std::string::npos)
        return Status::bad_param("--clip " + c.clip + ": '{{' cannot be written into a job template");
      const std::string base = "Node" + std::to_string(n + 1) + identifier(c.clip);
      const std::string where = b.path(base, c.path, "IN", "clip " + c.clip + " of node " + std::to_string(n + 1) +
                                                               " (" + fx.plugin_id + ")");
      b.expression("--clip");
      b.expression(c.clip + "=" + where + (c.layer.empty() ? "" : ":" + c.layer));
    }
  }
  b.expression("-o");
  b.expression(b.path("Output", job.output, "OUT", "the output"));
  for (size_t i = 0; i < job.previews.size(); ++i) {
    const PreviewSpec& p = job.previews[i];
    if (p.layer.find("{{") != std::string::npos)
      return Status::bad_param("--preview " + p.layer + ": '{{' cannot be written into a job template");
    const std::string where =
        b.path("Preview" + std::to_string(i + 1), p.path, "OUT", "preview " + std::to_string(i + 1));
    b.expression("--preview");
    b.expression(p.layer.empty() ? where : p.layer + "=" + where);
  }
  return Status::ok();
}

// The SharedWork step's arguments: the Render task's, run directly (not
// through the progress script), over every frame, doing the shared work only.
std::vector<std::string> shared_work_args(const std::vector<std::string>& render_args) {
  std::vector<std::string> out;
  for (size_t i = 2; i < render_args.size(); ++i) {  // [0]: the task script, [1]: celfx, the command
    const std::string& a = render_args[i];
    if (a == "--skip-existing" || a == "--progress-lines") continue;
    out.push_back(a == "{{Task.Param.Frame}}" ? "{{Param.Frames}}" : a);
    if (a == "{{Task.Param.Frame}}") out.push_back("--shared-work-only");
  }
  return out;
}

void write_args(std::ostream& y, const std::vector<std::string>& args) {
  y << "        args:\n";
  for (const std::string& a : args) y << "        - " << quoted(a) << "\n";
}

std::string template_text(const Job& job, const BundleSpec& spec, const TemplateBuilder& b) {
  std::ostringstream y;
  y << "# Written by `celfx job`. Run it here with\n"
    << "#   openjd run template.yaml -p file://run_parameters.yaml\n"
    << "# or submit this folder (a job bundle) to a render manager that takes OpenJD.\n"
    << "specificationVersion: jobtemplate-2023-09\n"
    << "extensions: [TASK_CHUNKING]\n"
    << "name: " << quoted("celfx " + fs::path(job.output).filename().string()) << "\n"
    << "parameterDefinitions:\n";
  for (const Param& p : b.params()) {
    y << "- name: " << p.name << "\n  type: " << p.type << "\n";
    if (!p.object_type.empty()) y << "  objectType: " << p.object_type << "\n";
    if (!p.data_flow.empty()) y << "  dataFlow: " << p.data_flow << "\n";
    if (p.is_int) y << "  minValue: " << p.min_value << "\n  default: " << p.value << "\n";
    // PATH defaults must be relative to the template: the values live in
    // parameter_values.yaml instead. Other defaults keep the template usable alone.
    if (p.type == "STRING") y << "  default: " << quoted(p.value) << "\n";
    y << "  description: " << quoted(p.description) << "\n";
  }
  y << "steps:\n";
  if (!spec.shared_work.empty()) {
    std::string what;
    for (const std::string& w : spec.shared_work) what += (what.empty() ? "" : "; ") + w;
    y << "- name: SharedWork\n"
      << "  description: " << quoted("work shared by every frame, done once: " + what) << "\n"
      << "  script:\n"
      << "    actions:\n"
      << "      onRun:\n"
      << "        command: \"{{Param.Celfx}}\"\n";
    write_args(y, shared_work_args(b.args()));
  }
  y << "- name: Render\n";
  if (!spec.shared_work.empty()) y << "  dependencies:\n  - dependsOn: SharedWork\n";
  y << "  parameterSpace:\n"
    << "    taskParameterDefinitions:\n"
    << "    - name: Frame\n"
    << "      type: CHUNK[INT]\n"
    << "      range: \"{{Param.Frames}}\"\n"
    << "      chunks:\n"
    << "        defaultTaskCount: \"{{Param.ChunkSize}}\"\n"
    << "        targetRuntimeSeconds: \"{{Param.TaskSeconds}}\"\n"
    << "        rangeConstraint: CONTIGUOUS\n"
    << "  script:\n"
    << "    embeddedFiles:\n"
    << "    - name: Render\n"
    << "      type: TEXT\n"
    << "      data: |\n";
  std::istringstream script(kTaskScript);
  for (std::string line; std::getline(script, line);) y << (line.empty() ? "" : "        " + line) << "\n";
  y << "    actions:\n"
    << "      onRun:\n"
    << "        command: bash\n";
  write_args(y, b.args());
  // SIGTERM first: celfx deletes the frame it was writing; then SIGKILL.
  y << "        cancelation:\n"
    << "          mode: NOTIFY_THEN_TERMINATE\n"
    << "          notifyPeriodInSeconds: 30\n";
  return y.str();
}

std::string yaml_value(const Param& p) { return p.is_int ? p.value : quoted(p.value); }

Status write_file(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
  f.close();
  if (!f) return Status::error("cannot write " + path.string());
  return Status::ok();
}

}  // namespace

std::string openjd_range(const std::vector<int>& frames) {
  std::string out;
  for (size_t i = 0; i < frames.size();) {
    size_t j = i;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
    if (!out.empty()) out += ",";
    out += std::to_string(frames[i]);
    if (j > i) out += "-" + std::to_string(frames[j]);
    i = j + 1;
  }
  return out;
}

Status write_openjd_bundle(const Job& job, const BundleSpec& spec) {
  TemplateBuilder b;
  if (Status s = build(b, job, spec); !s) return s;
  std::string values = "parameterValues:\n", run_values;
  for (const Param& p : b.params()) {
    values += "- name: " + p.name + "\n  value: " + yaml_value(p) + "\n";
    run_values += p.name + ": " + yaml_value(p) + "\n";
  }
  const fs::path dir(job.openjd_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Status::error("--openjd " + job.openjd_dir + ": cannot create the folder: " + ec.message());
  if (Status s = write_file(dir / "template.yaml", template_text(job, spec, b)); !s) return s;
  if (Status s = write_file(dir / "parameter_values.yaml", values); !s) return s;
  return write_file(dir / "run_parameters.yaml", run_values);
}

}  // namespace celfx::runner
