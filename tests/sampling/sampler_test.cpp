#include <gtest/gtest.h>

#include <set>

#include "closed_form_predictors.h"
#include "sampling/compositional_sampler.h"
#include "sampling/inpainting_sampler.h"
#include "sampling/sampler_registry.h"
#include "util/error.h"

namespace pcmdm {
namespace {

using testing::AffinePredictor;

std::vector<SegmentPlan> three_segments() {
  auto text = [](float v) { return torch::full({4}, v); };
  return {{text(1.0f), 12}, {text(-2.0f), 9}, {text(3.0f), 15}};
}

struct Fixture {
  GaussianDiffusion diffusion = GaussianDiffusion::cosine(1000, 20, torch::kCPU);
  AncestralReverse reverse{diffusion};
};

TEST(Samplers, EverySamplerReturnsTheWholeCanvas) {
  Fixture f;
  for (const auto& name : names_of(sampler_catalogue())) {
    AffinePredictor model(6, 3);
    NoiseSource noise(7, torch::kCPU);
    auto sampler = make_sampler(name, SamplerOptions{});
    auto canvas = sampler->sample(model, f.reverse, three_segments(), noise);
    EXPECT_EQ(canvas.size(0), 12 + 9 + 15) << name;
    EXPECT_EQ(canvas.size(1), 6) << name;
    EXPECT_TRUE(torch::isfinite(canvas).all().item<bool>()) << name;
    EXPECT_LT(canvas.abs().max().item<float>(), 100.0f) << name << ": padding leaked into the canvas";
  }
}

TEST(Samplers, SameSeedSameMotionOtherSeedOtherMotion) {
  Fixture f;
  for (const auto& name : names_of(sampler_catalogue())) {
    AffinePredictor model(6, 3);
    auto run = [&](uint64_t seed) {
      NoiseSource noise(seed, torch::kCPU);
      return make_sampler(name, SamplerOptions{})->sample(model, f.reverse, three_segments(), noise);
    };
    EXPECT_TRUE(torch::equal(run(3), run(3))) << name;
    EXPECT_FALSE(torch::equal(run(3), run(4))) << name;
  }
}

TEST(Samplers, SingleSegmentWorksForEverySampler) {
  Fixture f;
  for (const auto& name : names_of(sampler_catalogue())) {
    AffinePredictor model(5, 2);
    NoiseSource noise(1, torch::kCPU);
    auto canvas = make_sampler(name, SamplerOptions{})->sample(model, f.reverse, {{torch::ones({4}), 10}}, noise);
    EXPECT_EQ(canvas.size(0), 10) << name;
  }
}

TEST(InpaintingSampler, InpaintingKeepsKnownFramesExactly) {
  Fixture f;
  AffinePredictor model(6, 0);
  SamplerOptions options;
  options.inpaint_frames = 4;
  InpaintingSampler sampler(options);
  NoiseSource noise(11, torch::kCPU);
  auto segments = three_segments();
  auto canvas = sampler.sample(model, f.reverse, segments, noise);
  ASSERT_EQ(sampler.inpainted_prefixes().size(), 2u);
  // Segment i's k inpainted frames end up exactly equal to the last k frames of segment i-1.
  int end_of_previous = segments[0].n_frames;
  for (size_t i = 0; i < 2; ++i) {
    auto known = canvas.narrow(0, end_of_previous - 4, 4);
    EXPECT_TRUE(torch::equal(sampler.inpainted_prefixes()[i], known)) << "segment " << i + 2;
    end_of_previous += segments[i + 1].n_frames;
  }
}

TEST(InpaintingSampler, OverwriteFollowsEquation8b) {
  auto x0 = torch::arange(24, torch::kFloat32).view({1, 6, 4});
  auto known = -torch::ones({1, 2, 4});
  auto expected = x0.clone();
  expected.narrow(1, 0, 2).fill_(-1);
  overwrite_known_frames(x0, known);
  EXPECT_TRUE(torch::equal(x0, expected));
}

TEST(CompositionalSampler, WindowsExtendHalfTheTransitionIntoEachNeighbour) {
  auto windows = CompositionalSampler::make_windows(three_segments(), 4);  // Eq. 11
  ASSERT_EQ(windows.size(), 3u);
  EXPECT_EQ(windows[0].first_frame, 0);
  EXPECT_EQ(windows[0].n_frames, 12 + 2);
  EXPECT_EQ(windows[1].first_frame, 12 - 2);
  EXPECT_EQ(windows[1].n_frames, 2 + 9 + 2);
  EXPECT_EQ(windows[2].first_frame, 21 - 2);
  EXPECT_EQ(windows[2].n_frames, 2 + 15);
}

TEST(CompositionalSampler, CompositionalOverlapIsMeanOfWindows) {
  Fixture f;
  for (int past : {0, 3}) {
    AffinePredictor model(6, past);
    SamplerOptions options;
    options.transition_frames = 4;
    CompositionalSampler sampler(options);
    auto windows = CompositionalSampler::make_windows(three_segments(), 4);
    int checked_steps = 0;
    sampler.observer = [&](int64_t, const torch::Tensor& x0_windows, const torch::Tensor& x0_canvas) {
      ++checked_steps;
      for (int frame = 0; frame < 36; ++frame) {
        std::vector<torch::Tensor> covering;
        for (size_t w = 0; w < windows.size(); ++w) {
          int local = frame - windows[w].first_frame;
          if (local >= 0 && local < windows[w].n_frames) covering.push_back(x0_windows[int64_t(w)][local]);
        }
        ASSERT_GE(covering.size(), 1u);
        ASSERT_LE(covering.size(), 2u);
        // Eq. 14-16: inside the L_Tr overlap frames w = 1/2, elsewhere the window's own prediction.
        bool in_overlap = (frame >= 10 && frame < 14) || (frame >= 19 && frame < 23);
        EXPECT_EQ(covering.size() == 2, in_overlap) << "frame " << frame;
        auto expected = covering.size() == 2 ? (covering[0] + covering[1]) / 2 : covering[0];
        EXPECT_TRUE(torch::allclose(x0_canvas[frame], expected, 1e-6, 1e-6)) << "frame " << frame;
      }
    };
    NoiseSource noise(5, torch::kCPU);
    sampler.sample(model, f.reverse, three_segments(), noise);
    EXPECT_EQ(checked_steps, 20);
  }
}

TEST(CompositionalSampler, AllWindowsOfAStepGoThroughOneBatchedCall) {
  Fixture f;
  AffinePredictor model(6, 3);
  CompositionalSampler sampler(SamplerOptions{});
  NoiseSource noise(5, torch::kCPU);
  sampler.sample(model, f.reverse, three_segments(), noise);
  // The first step runs the windows in turn (window i's past needs window i-1's x̂_0), every
  // later step is one call for all windows.
  EXPECT_EQ(model.network_calls(), 3 + 19);
  EXPECT_EQ(model.last_batch_rows, 3);
}

TEST(CompositionalSampler, SequentialWindowsFollowTheAuthorsOrder) {
  Fixture f;
  AffinePredictor model(6, 3);
  SamplerOptions options;
  options.sequential_windows = true;
  CompositionalSampler sampler(options);
  NoiseSource noise(5, torch::kCPU);
  sampler.sample(model, f.reverse, three_segments(), noise);
  EXPECT_EQ(model.network_calls(), 3 * 20);
}

TEST(CheckPlan, RejectsSegmentsTooShortOrTooLong) {
  SamplerOptions options;
  options.transition_frames = 10;
  std::vector<SegmentPlan> plan{{torch::ones({4}), 30}, {torch::ones({4}), 8}};
  EXPECT_THROW(check_plan("compositional", plan, options, 200), Error);
  EXPECT_NO_THROW(check_plan("independent", plan, options, 200));
  EXPECT_THROW(check_plan("independent", plan, options, 20), Error);
  EXPECT_THROW(check_plan("independent", {}, options, 200), Error);
  EXPECT_THROW(make_sampler("bogus", options), Error);
}

}  // namespace
}  // namespace pcmdm

namespace pcmdm {
namespace {

// The registry is the one list: names are unique, every entry builds a sampler answering to its
// name, and what it says about streaming is what serve offers.
TEST(SamplerRegistry, EveryEntryBuildsTheSamplerItNames) {
  std::set<std::string> names;
  for (const SamplerEntry& e : sampler_registry()) {
    EXPECT_TRUE(names.insert(e.info.name).second) << e.info.name << " registered twice";
    EXPECT_FALSE(e.info.summary.empty()) << e.info.name;
    EXPECT_NE(e.make(SamplerOptions{}), nullptr) << e.info.name;
    if (!e.info.streams) EXPECT_FALSE(e.info.why_not_streams.empty()) << e.info.name;
  }
  EXPECT_EQ(names_of(sampler_catalogue(), true),
            (std::vector<std::string>{"independent", "autoregressive", "inpainting"}));
  EXPECT_EQ(joined_names(sampler_catalogue(), "|"), "independent|autoregressive|inpainting|compositional");
}

// A run's state belongs to the run: a second sample() started from inside the first (here from
// its per-step observer) leaves the first one's result as it would have been alone.
TEST(CompositionalSampler, SampleIsReentrant) {
  Fixture f;
  AffinePredictor model(6, 3);
  CompositionalSampler alone(SamplerOptions{});
  NoiseSource noise_alone(9, torch::kCPU);
  const torch::Tensor expected = alone.sample(model, f.reverse, three_segments(), noise_alone);

  CompositionalSampler sampler(SamplerOptions{});
  int nested = 0;
  sampler.observer = [&](int64_t t, const torch::Tensor&, const torch::Tensor&) {
    if (t != 10 || nested++) return;
    NoiseSource other(1, torch::kCPU);
    sampler.sample(model, f.reverse, {{torch::ones({4}), 7}}, other);  // another plan entirely
  };
  NoiseSource noise(9, torch::kCPU);
  const torch::Tensor got = sampler.sample(model, f.reverse, three_segments(), noise);
  EXPECT_EQ(nested, 2);  // the nested run's observer call at t = 10 returned at once
  EXPECT_TRUE(torch::equal(got, expected));
}

}  // namespace
}  // namespace pcmdm
