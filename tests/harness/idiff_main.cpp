// SPDX-License-Identifier: Apache-2.0
// celfx-idiff: compares two multi-layer images; exit 0 pass, 1 fail, 2 error.
// Usage: celfx-idiff [--fail F] [--failpercent P] [--hardfail H] [--warn W]
//                    [--diff DIFF.exr] RESULT REFERENCE
#include <CLI/CLI.hpp>
#include <iostream>

#include "core/io/exr_io.h"
#include "tests/harness/image_compare.h"

int main(int argc, char** argv) {
  using namespace celfx;
  CLI::App app("Compare a result image with a reference, per layer and channel");
  test::CompareThresholds t;
  std::string result_path, reference_path, diff_path;
  app.add_option("--fail", t.fail, "Absolute error above which a pixel fails");
  app.add_option("--failpercent", t.fail_percent, "Percent of failing pixels allowed per channel");
  app.add_option("--hardfail", t.hard_fail, "Absolute error no pixel may exceed");
  app.add_option("--warn", t.warn, "Absolute error above which a pixel is reported");
  app.add_option("--where", t.where,
                 "Compare only where this channel (layer.channel) is above 0 in either image; "
                 "--failpercent is then a share of those pixels");
  app.add_option("--diff", diff_path, "Write |result - reference| here when the comparison fails");
  app.add_option("result", result_path, "Image to check")->required();
  app.add_option("reference", reference_path, "Reference image")->required();
  CLI11_PARSE(app, argc, argv);

  LayerSet result, reference;
  for (auto [set, path] : {std::pair{&result, &result_path}, std::pair{&reference, &reference_path}}) {
    Status s = read_layers(*set, *path);
    if (!s) {
      std::cerr << "celfx-idiff: " << s.message() << "\n";
      return 2;
    }
  }
  test::CompareResult r;
  if (Status s = test::compare_layer_sets(r, result, reference, t); !s) {
    std::cerr << "celfx-idiff: " << s.message() << "\n";
    return 2;
  }
  std::cout << "Comparing " << result_path << " with " << reference_path << "\n" << r.report();
  if (!r.pass && !diff_path.empty()) {
    if (Status s = test::write_diff_image(diff_path, result, reference); s)
      std::cout << "diff image: " << diff_path << "\n";
    else
      std::cerr << "celfx-idiff: " << s.message() << "\n";
  }
  return r.pass ? 0 : 1;
}
