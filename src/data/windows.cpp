#include "data/windows.h"

#include <algorithm>
#include <map>

#include "util/error.h"

namespace pcmdm {

std::vector<Window> clip_windows(int n_frames, int min_len, int max_len) {
  if (min_len < 1 || max_len < min_len) fail_internal("clip_windows: bad length range");
  if (n_frames < min_len) return {};
  if (n_frames <= max_len) return {{0, n_frames}};
  std::vector<Window> out;
  for (int first = 0; first + max_len <= n_frames; first += max_len) out.push_back({first, max_len});
  if (out.back().first + max_len < n_frames) out.push_back({n_frames - max_len, max_len});
  return out;
}

namespace {
uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
}  // namespace

std::vector<PairCut> pair_cuts(int n_frames, int min_len, int max_len, uint64_t seed) {
  if (min_len < 1 || max_len < min_len) fail_internal("pair_cuts: bad length range");
  std::vector<PairCut> out;
  uint64_t state = seed;
  auto draw = [&] { return min_len + int(splitmix64(state) % uint64_t(max_len - min_len + 1)); };
  for (int first = 0; n_frames - first >= 2 * min_len;) {
    const int available = n_frames - first;
    int n1 = draw(), n2 = draw();
    const bool last = n1 + n2 >= available;
    n1 = std::min(n1, available - min_len);  // both parts keep at least min_len frames
    n2 = std::min(n2, available - n1);
    out.push_back({first, n1, n2});
    if (last) break;
    first += (n1 + n2) / 2;
  }
  return out;
}

uint64_t stable_hash(const std::string& s) {
  uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a 64 offset basis
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;  // FNV prime
  }
  return h;
}

Sample make_sample(const Skeleton& skeleton, const Motion& motion, int first, std::vector<Segment> segments,
                   const FeatureOptions& options, const std::string& source, Split split) {
  Sample s;
  s.source = source;
  s.split = split;
  s.first_frame = first;
  s.segments = std::move(segments);
  const int total = s.n_frames();
  if (first < 0 || total < 1 || first + total > motion.n_frames)
    fail_internal("make_sample: frames " + std::to_string(first) + "+" + std::to_string(total) + " outside " +
                  std::to_string(motion.n_frames));
  const Features f = motion_to_features(skeleton, motion.slice(first, total), options);  // one clip
  s.features.assign(f.values.begin(), f.values.end());
  return s;
}

std::vector<Split> assign_splits(const std::vector<SplitItem>& items) {
  std::vector<Split> out(items.size(), Split::Train);
  auto split_group = [&](std::vector<size_t> group) {
    std::sort(group.begin(), group.end(), [&](size_t a, size_t b) {
      const uint64_t ha = stable_hash(items[a].name), hb = stable_hash(items[b].name);
      return ha != hb ? ha < hb : items[a].name < items[b].name;
    });
    const size_t n_held = std::max<size_t>(1, group.size() / 10);
    for (size_t i = 0; i < group.size(); ++i)
      out[group[i]] = i < n_held ? Split::Val : i < 2 * n_held ? Split::Test : Split::Train;
  };
  std::map<std::string, std::vector<size_t>> groups, pooled;
  for (size_t i = 0; i < items.size(); ++i) groups[items[i].key].push_back(i);
  for (auto& [key, group] : groups) {
    if (group.size() >= 5)
      split_group(group);
    else
      for (size_t i : group) pooled[items[i].fallback_key].push_back(i);
  }
  for (auto& [key, group] : pooled)
    if (group.size() >= 5) split_group(group);
  return out;
}

}  // namespace pcmdm
