#include "motion/mirror.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>

#include "util/error.h"

namespace pcmdm {

namespace {

// The two ground-plane axes, as in features.cpp: the first is the lateral one for every up axis
// (the canonical forward, +Z or -Y, is the second or not in the plane's first axis).
int lateral_axis(int up) { return up == 0 ? 1 : 0; }

// Every way a name can carry its side, as (left, right) spellings and where they may stand.
enum class Where { Anywhere, Prefix, Suffix, PrefixBeforeCapital };
struct SideSpelling {
  const char* left;
  const char* right;
  Where where;
};
const SideSpelling kSpellings[] = {
    {"Left", "Right", Where::Anywhere}, {"left", "right", Where::Anywhere}, {"LEFT", "RIGHT", Where::Anywhere},
    {"_L", "_R", Where::Suffix},        {"_l", "_r", Where::Suffix},        {".L", ".R", Where::Suffix},
    {"L_", "R_", Where::Prefix},        {"l_", "r_", Where::Prefix},        {"L", "R", Where::PrefixBeforeCapital},
};

// The names `name` turns into when one of its side spellings is swapped (empty if it has none).
std::vector<std::string> swapped_names(const std::string& name) {
  std::vector<std::string> out;
  for (const SideSpelling& s : kSpellings) {
    for (int side = 0; side < 2; ++side) {
      const std::string from = side == 0 ? s.left : s.right, to = side == 0 ? s.right : s.left;
      if (name.size() < from.size()) continue;
      switch (s.where) {
        case Where::Anywhere:
          for (size_t at = name.find(from); at != std::string::npos; at = name.find(from, at + 1))
            out.push_back(name.substr(0, at) + to + name.substr(at + from.size()));
          break;
        case Where::Prefix:
          if (name.compare(0, from.size(), from) == 0) out.push_back(to + name.substr(from.size()));
          break;
        case Where::Suffix:
          if (name.compare(name.size() - from.size(), from.size(), from) == 0)
            out.push_back(name.substr(0, name.size() - from.size()) + to);
          break;
        case Where::PrefixBeforeCapital:
          if (name.size() > 1 && name.compare(0, 1, from) == 0 && std::isupper(static_cast<unsigned char>(name[1])))
            out.push_back(to + name.substr(1));
          break;
      }
    }
  }
  return out;
}

double determinant(const Mat3& m) {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
}

// The 24 signed axis permutations with determinant -1: the reflections a mirror can induce in a
// joint's frame when the skeleton's local axes are aligned with its bones (BVH rigs are).
std::vector<Mat3> signed_reflections() {
  std::vector<Mat3> out;
  std::array<int, 3> perm{0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs) {
      Mat3 k{};
      for (int r = 0; r < 3; ++r) k[3 * r + perm[r]] = (signs >> r) & 1 ? -1.0 : 1.0;
      if (determinant(k) < 0) out.push_back(k);
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return out;
}

double inner(const Mat3& a, const Mat3& b) {
  double s = 0;
  for (int i = 0; i < 9; ++i) s += a[i] * b[i];
  return s;
}

Mat3 rotation_at(const float* row, int joint) {
  Rot6d d;
  for (int i = 0; i < 6; ++i) d[i] = row[3 + 6 * joint + i];
  return rotation_6d_to_matrix(d);
}

}  // namespace

std::vector<int> mirror_partners(const Skeleton& skeleton, const std::string& where) {
  const int J = skeleton.n_joints();
  std::vector<int> partner(size_t(J), -1);
  for (int j = 0; j < J; ++j) {
    const std::vector<std::string> candidates = swapped_names(skeleton.names[j]);
    partner[j] = j;
    for (const std::string& c : candidates)
      if (const int k = skeleton.index_of(c); k >= 0 && k != j) {
        partner[j] = k;
        break;
      }
    check_input(candidates.empty() || partner[j] != j, where,
                "joint '" + skeleton.names[j] + "' names a side but no joint has the other side's name");
  }
  for (int j = 0; j < J; ++j) {
    check_input(partner[partner[j]] == j, where,
                "joints '" + skeleton.names[j] + "' and '" + skeleton.names[partner[j]] + "' do not pair up");
    const int p = skeleton.parents[j], pp = skeleton.parents[partner[j]];
    check_input((p < 0 && pp < 0) || (p >= 0 && pp >= 0 && partner[p] == pp), where,
                "the parents of '" + skeleton.names[j] + "' and '" + skeleton.names[partner[j]] +
                    "' are not mirror joints");
  }
  return partner;
}

MirrorFinder::MirrorFinder(const Skeleton& skeleton, const std::string& where)
    : skeleton_(skeleton), where_(where), partner_(mirror_partners(skeleton, where)) {
  const int lateral = lateral_axis(skeleton.up_axis);
  world_ = identity3();
  world_[4 * lateral] = -1;
  lateral_velocity_ = 1;  // features.cpp writes the first ground-plane axis first, and it is lateral
  sums_.assign(size_t(skeleton.n_joints()), Mat3{});
}

// A single frame is rarely symmetric (a walk swings one arm forward, a bow clasps the hands off
// centre), but a data set's left and right sides are alike on average: the mean local rotation of
// j' is the mirror of j's, mean(L_j') ~ K_p^T mean(L_j) K_j. So keep the sum of every joint's local
// rotation (the root's over first frames only, where the heading is canonical, facing forward).
void MirrorFinder::add(const float* rows, int n_frames, int stride) {
  const int J = skeleton_.n_joints(), dim = 3 + 6 * J;
  check_input(stride >= 1, where_, "mirror: stride must be >= 1");
  for (int t = 0; t < n_frames; t += stride) {
    const float* row = rows + size_t(t) * size_t(dim);
    for (int j = t == 0 ? 0 : 1; j < J; ++j) {
      const Mat3 local = rotation_at(row, j);
      for (int i = 0; i < 9; ++i) sums_[j][i] += local[i];
    }
    ++frames_;
  }
}

// Parents first: K_j is the reflection that fits the rest offsets of j's children (a bone along
// +X on the left runs along -X on the right) and, among those, best maps the mean pose of j onto
// j' (the roll about the bone, which offsets cannot tell).
Mirror MirrorFinder::build() const {
  check_input(frames_ > 0, where_, "mirror: no frames to find the mirror's joint reflections from");
  const int J = skeleton_.n_joints();
  const std::vector<Mat3> candidates = signed_reflections();
  auto misses = [](const Mat3& k, const Vec3& of_j, const Vec3& of_partner) {
    const double miss = norm(sub(apply(transpose(k), of_j), of_partner));
    return miss > 0.02 * std::max(norm(of_j), norm(of_partner)) + 1e-9;
  };
  // What the children of j and of j' say: (offset of c, offset of c') pairs in j's frame.
  auto bones_of = [&](int j) {
    std::vector<std::pair<Vec3, Vec3>> bones;
    for (int c = 0; c < J; ++c)
      if (skeleton_.parents[c] == j) bones.push_back({skeleton_.offsets[c], skeleton_.offsets[partner_[c]]});
    if (skeleton_.has_end_site.size() == size_t(J) && skeleton_.has_end_site[j])
      bones.push_back({skeleton_.end_sites[j], skeleton_.end_sites[partner_[j]]});
    return bones;
  };
  Mirror m;
  m.partner = partner_;
  m.parents = skeleton_.parents;
  m.world = world_;
  m.lateral_velocity = lateral_velocity_;
  m.reflection.assign(size_t(J), Mat3{});
  for (int j = 0; j < J; ++j) {
    if (partner_[j] < j) continue;  // chosen with its partner: K_j' = K_j^T
    const int p = skeleton_.parents[j];
    const Mat3 left = p < 0 ? world_ : transpose(m.reflection[p]);
    const Mat3& mean_j = sums_[j];
    const Mat3& mean_partner = sums_[partner_[j]];
    const std::vector<std::pair<Vec3, Vec3>> bones = bones_of(j);
    Mat3 chosen{};
    double top = -std::numeric_limits<double>::infinity();
    std::string miss_what;
    for (const Mat3& k : candidates) {
      if (partner_[j] == j && k != transpose(k)) continue;  // a centre joint mirrors onto itself
      bool fits = true;
      for (const auto& [of_c, of_partner] : bones) fits = fits && !misses(k, of_c, of_partner);
      if (!fits) continue;
      if (const double score = inner(matmul(left, matmul(mean_j, k)), mean_partner); score > top) top = score, chosen = k;
    }
    check_input(top > -std::numeric_limits<double>::infinity(), where_,
                "mirror: the skeleton is not left/right symmetric: no reflection of '" + skeleton_.names[j] +
                    "' maps the bones below it onto those below '" + skeleton_.names[partner_[j]] +
                    "' within 2 %");
    m.reflection[j] = chosen;
    m.reflection[partner_[j]] = transpose(chosen);
  }
  return m;
}

void mirror_frame(const Mirror& mirror, const float* in, float* out) {
  const int J = int(mirror.partner.size());
  out[0] = in[0];
  out[1] = in[1];
  out[2] = in[2];
  out[mirror.lateral_velocity] = -in[mirror.lateral_velocity];
  for (int j = 0; j < J; ++j) {
    const int p = mirror.parents[j];
    const Mat3 left = p < 0 ? mirror.world : transpose(mirror.reflection[p]);
    const Mat3 mirrored = matmul(left, matmul(rotation_at(in, j), mirror.reflection[j]));  // L'_j' = K_p^T L_j K_j
    const Rot6d d = matrix_to_rotation_6d(mirrored);
    float* dst = out + 3 + 6 * mirror.partner[j];
    for (int i = 0; i < 6; ++i) dst[i] = float(d[i]);
  }
}

std::string mirror_text(const std::string& text) {
  static const std::pair<const char*, const char*> kWords[] = {
      {"left", "right"},         {"leftward", "rightward"},
      {"leftwards", "rightwards"}, {"clockwise", "counterclockwise"},
  };
  std::string out;
  size_t i = 0;
  while (i < text.size()) {
    if (!std::isalpha(static_cast<unsigned char>(text[i]))) {
      out += text[i++];
      continue;
    }
    size_t end = i;
    while (end < text.size() && std::isalpha(static_cast<unsigned char>(text[end]))) ++end;
    const std::string word = text.substr(i, end - i);
    std::string lower;
    for (char c : word) lower += char(std::tolower(static_cast<unsigned char>(c)));
    std::string swapped;
    for (const auto& [a, b] : kWords) {
      if (lower == a) swapped = b;
      if (lower == b) swapped = a;
    }
    if (lower == "anticlockwise") swapped = "clockwise";
    if (lower == "counter" && text.compare(end, 10, "-clockwise") == 0) swapped = "clockwise", end += 10;
    if (swapped.empty()) {
      out += word;
    } else {  // keep the case: all capitals, a leading capital, or lower case
      const bool all_upper = std::all_of(word.begin(), word.end(), [](char c) { return std::isupper(static_cast<unsigned char>(c)); });
      if (all_upper && word.size() > 1) {
        for (char& c : swapped) c = char(std::toupper(static_cast<unsigned char>(c)));
      } else if (std::isupper(static_cast<unsigned char>(word[0]))) {
        swapped[0] = char(std::toupper(static_cast<unsigned char>(swapped[0])));
      }
      out += swapped;
    }
    i = end;
  }
  return out;
}

}  // namespace pcmdm
