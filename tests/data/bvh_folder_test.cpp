// `--dataset bvh`: any folder of BVH files with texts from a TSV or <stem>.txt files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "data/prepare.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

// A CMU-layout two-joint file at 120 fps with `frames` frames; the root walks along Z.
std::string cmu_bvh(int frames, const std::string& child = "Spine") {
  std::string s =
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation "
      "Xrotation\n"
      " JOINT " +
      child +
      "\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "  End Site\n  {\n   OFFSET 0 5 0\n  }\n }\n}\nMOTION\nFrames: " +
      std::to_string(frames) + "\nFrame Time: 0.00833333\n";
  for (int t = 0; t < frames; ++t)
    s += "0 90 " + std::to_string(t * 0.5) + " 0 0 0 " + std::to_string(t % 7) + " 0 0\n";
  return s;
}

struct Folder {
  std::string dir = testing::make_temp_dir("bvhfolder");
  Folder() { std::filesystem::remove_all(dir), std::filesystem::create_directories(dir + "/sub"); }
  ~Folder() { std::filesystem::remove_all(dir); }
  void put(const std::string& rel, const std::string& text) { write_file_atomic(dir + "/" + rel, text); }
};

TEST(BvhFolder, TextsFromSideFilesAndResampledTo30Fps) {
  Folder f;
  f.put("walk.bvh", cmu_bvh(240));  // 2 s at 120 fps -> 60 frames at 30 fps
  f.put("walk.txt", "walk forward#walk/VERB forward/ADV#0.0#0.0\na person walks\n\nwalk forward\n");
  f.put("sub/run.bvh", cmu_bvh(121));
  f.put("sub/run.txt", "run\n");
  f.put("silent.bvh", cmu_bvh(200));  // no text: skipped with a warning
  const Dataset ds = prepare_dataset("bvh", f.dir, {});
  EXPECT_EQ(ds.name, "bvh");
  EXPECT_EQ(ds.skeleton.n_joints(), 2);
  EXPECT_EQ(ds.dim, 15);
  ASSERT_EQ(ds.sources.size(), 2u);
  EXPECT_EQ(ds.sources[0].name, "sub/run");
  EXPECT_EQ(ds.sources[0].n_frames, 31);
  EXPECT_EQ(ds.sources[1].name, "walk");
  EXPECT_EQ(ds.sources[1].n_frames, 60);
  ASSERT_EQ(ds.clips.size(), 2u);
  EXPECT_EQ(ds.clips[1].segments[0].texts, (std::vector<std::string>{"walk forward", "a person walks"}));
  // Root height 90 cm = 0.9 m; walking 0.5 cm per 1/120 s = 2 cm per frame at 30 fps.
  EXPECT_NEAR(ds.clips[1].features[0], 0.9, 1e-6);
  EXPECT_NEAR(std::hypot(ds.clips[1].features[15 + 1], ds.clips[1].features[15 + 2]), 0.02, 1e-6);
  ASSERT_EQ(ds.warnings.size(), 1u);
  EXPECT_NE(ds.warnings[0].find("silent"), std::string::npos);
}

TEST(BvhFolder, TextsFromALabelTable) {
  Folder f;
  f.put("a.bvh", cmu_bvh(100));
  f.put("b.bvh", cmu_bvh(100));
  f.put("labels.tsv", "# stem\ttext\na\twave hello\na\twave with the right hand\nb\tbow\n");
  PrepareOptions opt;
  opt.labels = f.dir + "/labels.tsv";
  const Dataset ds = prepare_dataset("bvh", f.dir, opt);
  ASSERT_EQ(ds.clips.size(), 2u);
  EXPECT_EQ(ds.clips[0].segments[0].texts, (std::vector<std::string>{"wave hello", "wave with the right hand"}));
  EXPECT_EQ(ds.clips[1].segments[0].texts, (std::vector<std::string>{"bow"}));

  f.put("bad.tsv", "a wave hello\n");
  opt.labels = f.dir + "/bad.tsv";
  try {
    prepare_dataset("bvh", f.dir, opt);
    FAIL() << "expected BadInput";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.tsv: line 1"), std::string::npos) << e.what();
  }
}

TEST(BvhFolder, MixedSkeletonsAreOneClearError) {
  Folder f;
  f.put("a.bvh", cmu_bvh(100));
  f.put("a.txt", "walk\n");
  f.put("b.bvh", cmu_bvh(100, "Chest"));
  f.put("b.txt", "walk\n");
  try {
    prepare_dataset("bvh", f.dir, {});
    FAIL() << "expected BadInput";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(msg.find("b.bvh"), std::string::npos) << msg;
    EXPECT_NE(msg.find("a.bvh"), std::string::npos) << msg;
    EXPECT_NE(msg.find("skeleton"), std::string::npos) << msg;
  }
}

TEST(BvhFolder, EmptyOrUnlabelledFolderIsBadInput) {
  Folder f;
  EXPECT_THROW(prepare_dataset("bvh", f.dir, {}), Error);
  f.put("a.bvh", cmu_bvh(100));
  EXPECT_THROW(prepare_dataset("bvh", f.dir, {}), Error);
  EXPECT_THROW(prepare_dataset("unknown", f.dir, {}), Error);
}

}  // namespace
}  // namespace pcmdm
