// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "ofx_support/runner/command_line.h"
#include "ofx_support/runner/pipeline.h"

using namespace celfx;
using namespace celfx::runner;

TEST(CommandLine, ParsesAChainInOrder) {
  Job j;
  ASSERT_TRUE(parse_command_line(j, {"in.####.exr", "--frames", "1-8", "--fx", "org.celfx.A", "a=1", "b=0.3,0.8",
                                     "--clip", "Background=bg.exr:plate", "--fx", "org.celfx.B", "c=x@1;y@2",
                                     "-o", "out.####.exr", "--preview", "shadow=p.####.png", "--threads", "2",
                                     "-v", "--gpu", "--scale", "0.5"})
                  .is_ok());
  EXPECT_EQ(j.mode, Job::Mode::Process);
  EXPECT_EQ(j.input, "in.####.exr");
  EXPECT_EQ(j.frames, "1-8");
  ASSERT_EQ(j.fx.size(), 2u);
  EXPECT_EQ(j.fx[0].plugin_id, "org.celfx.A");
  EXPECT_EQ(j.fx[0].assignments, (std::vector<std::string>{"a=1", "b=0.3,0.8"}));
  ASSERT_EQ(j.fx[0].clips.size(), 1u);
  EXPECT_EQ(j.fx[0].clips[0].clip, "Background");
  EXPECT_EQ(j.fx[0].clips[0].path, "bg.exr");
  EXPECT_EQ(j.fx[0].clips[0].layer, "plate");
  EXPECT_EQ(j.fx[1].assignments, (std::vector<std::string>{"c=x@1;y@2"}));
  EXPECT_EQ(j.output, "out.####.exr");
  ASSERT_EQ(j.previews.size(), 1u);
  EXPECT_EQ(j.previews[0].layer, "shadow");
  EXPECT_EQ(j.threads, 2);
  EXPECT_TRUE(j.verbose);
  EXPECT_TRUE(j.gpu);
  EXPECT_DOUBLE_EQ(j.scale, 0.5);
}

TEST(CommandLine, ListInfoHelp) {
  Job j;
  ASSERT_TRUE(parse_command_line(j, {"list"}).is_ok());
  EXPECT_EQ(j.mode, Job::Mode::List);
  ASSERT_TRUE(parse_command_line(j, {"info", "org.celfx.Blur"}).is_ok());
  EXPECT_EQ(j.mode, Job::Mode::Info);
  EXPECT_EQ(j.info_id, "org.celfx.Blur");
  ASSERT_TRUE(parse_command_line(j, {}).is_ok());
  EXPECT_EQ(j.mode, Job::Mode::Help);
}

TEST(CommandLine, ErrorsNameTheArgument) {
  Job j;
  auto msg = [&](std::vector<std::string> a) { return parse_command_line(j, a).message(); };
  EXPECT_NE(msg({"in.exr"}).find("-o"), std::string::npos);
  EXPECT_NE(msg({"-o", "x.exr"}).find("no input"), std::string::npos);
  EXPECT_NE(msg({"in.exr", "--bogus", "-o", "x.exr"}).find("'--bogus'"), std::string::npos);
  EXPECT_NE(msg({"in.exr", "--threads", "zero", "-o", "x.exr"}).find("--threads"), std::string::npos);
  EXPECT_NE(msg({"in.exr", "--scale", "2", "-o", "x.exr"}).find("--scale"), std::string::npos);
  EXPECT_NE(msg({"in.exr", "--clip", "A=b.exr", "-o", "x.exr"}).find("must follow the --fx"), std::string::npos);
  EXPECT_NE(msg({"in.exr", "--fx", "X", "stray", "-o", "x.exr"}).find("'stray'"), std::string::npos);
  EXPECT_NE(msg({"in.exr", "-o"}).find("-o expects a value"), std::string::npos);
}

TEST(OutputLayers, ParsesTheAdapterSpec) {
  auto l = parse_output_layers("shadow:R,G,B,A;N:X,Y,Z;bad;:R");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].name, "shadow");
  EXPECT_EQ(l[1].channels, (std::vector<std::string>{"X", "Y", "Z"}));
}

TEST(CommandLine, JobTakesTheUsualArgumentsAndItsOwn) {
  Job j;
  ASSERT_TRUE(parse_command_line(j, {"--no-progress", "job", "--openjd", "bundle", "--chunk-size", "8", "in.####.exr",
                                     "--fx", "org.celfx.A", "a=1", "-o", "out.####.exr"})
                  .is_ok());
  EXPECT_EQ(j.mode, Job::Mode::Job);
  EXPECT_EQ(j.openjd_dir, "bundle");
  EXPECT_EQ(j.chunk_size, 8);
  EXPECT_EQ(j.input, "in.####.exr");
  ASSERT_EQ(j.fx.size(), 1u);
  EXPECT_EQ(j.fx[0].assignments, (std::vector<std::string>{"a=1"}));
  ASSERT_TRUE(parse_command_line(j, {"in.####.exr", "--skip-existing", "--progress-lines", "-o", "o.####.exr"}).is_ok());
  EXPECT_TRUE(j.skip_existing);
  EXPECT_TRUE(j.progress_lines);
  EXPECT_EQ(j.chunk_size, 0) << "0: sized from a timed frame";
}

TEST(CommandLine, JobErrorsNameTheArgument) {
  Job j;
  auto msg = [&](std::vector<std::string> a) { return parse_command_line(j, a).message(); };
  EXPECT_NE(msg({"job", "in.exr", "-o", "x.exr"}).find("--openjd DIR"), std::string::npos);
  EXPECT_NE(msg({"job", "--openjd", "b", "--chunk-size", "0", "in.exr", "-o", "x.exr"}).find("got '0'"),
            std::string::npos);
  EXPECT_NE(msg({"job", "--openjd", "b", "--chunk-size", "-3", "in.exr", "-o", "x.exr"}).find("--chunk-size"),
            std::string::npos);
  EXPECT_NE(msg({"in.exr", "--openjd", "b", "-o", "x.exr"}).find("belong to 'celfx job'"), std::string::npos);
  EXPECT_NE(msg({"job", "--openjd", "b", "in.exr"}).find("-o"), std::string::npos);
}
