// BVH reader: HIERARCHY (ROOT / JOINT / End Site / OFFSET / CHANNELS) and MOTION (Frames,
// Frame Time, one line of channel values per frame). Written to be fuzz-safe: every count is
// bounded, nothing recurses, every number is checked, and all failures are BadInput naming the
// file and line.
#include "io/bvh.h"

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {

namespace {

constexpr int kMaxJoints = 1024;
constexpr int64_t kMaxFrames = 10'000'000;
constexpr size_t kMaxLineLength = 4u << 20;  // 4 MiB: ~28 chars per value for 1024 x 6 channels
constexpr size_t kMaxTokenLength = 1024;
constexpr double kStaticEps = 1e-9;

// Blanks inside a line; '\n' and '\r' end lines.
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }
bool is_newline(char c) { return c == '\n' || c == '\r'; }
std::string lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}
std::string quoted(std::string_view s) {
  std::string r = "'";
  r.append(s.substr(0, 40));
  if (s.size() > 40) r += "...";
  for (char& c : r)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return r + "'";
}

// One BVH channel: a position or a rotation about axis 0 (X), 1 (Y) or 2 (Z).
struct Channel {
  bool rotation = false;
  int axis = 0;
};

struct JointDecl {
  std::string name;
  int parent = -1;
  Vec3 offset{0, 0, 0};
  Vec3 end_site{0, 0, 0};
  bool has_end_site = false;
  std::vector<Channel> channels;
  int line = 0;
};

struct Token {
  std::string_view text;
  int line = 0;
};

// Reads the file as lines (\n, \r\n or \r endings) and the hierarchy as a token stream.
class Scanner {
 public:
  Scanner(const std::string& text, const std::string& where) : text_(text), where_(where) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    fail_input(where_, "line " + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void fail_eof(const std::string& what) const {
    fail_input(where_, "unexpected end of file (line " + std::to_string(line_) + "): " + what);
  }

  // Next whitespace-separated token; braces are always tokens of their own.
  bool next_token(Token& tok) {
    while (true) {
      while (pos_ < text_.size() && is_space(text_[pos_])) advance_in_line();
      if (pos_ >= text_.size()) return false;
      if (is_newline(text_[pos_])) {
        end_line();
        continue;
      }
      break;
    }
    size_t start = pos_;
    if (text_[pos_] == '{' || text_[pos_] == '}') {
      advance_in_line();
    } else {
      while (pos_ < text_.size() && !is_space(text_[pos_]) && !is_newline(text_[pos_]) && text_[pos_] != '{' &&
             text_[pos_] != '}') {
        advance_in_line();
        if (pos_ - start > kMaxTokenLength) fail(line_, "token longer than 1024 characters");
      }
    }
    tok = {std::string_view(text_).substr(start, pos_ - start), line_};
    return true;
  }
  Token expect_token(const std::string& what) {
    Token t;
    if (!next_token(t)) fail_eof("expected " + what);
    return t;
  }
  // Is the next token on the current line? (does not consume it)
  bool token_on_this_line() const {
    size_t p = pos_;
    while (p < text_.size() && is_space(text_[p])) ++p;
    return p < text_.size() && !is_newline(text_[p]);
  }

  // Rest of the current line, then whole lines; false at end of file.
  bool next_line(std::string_view& line, int& number) {
    if (pos_ >= text_.size()) return false;
    size_t start = pos_;
    size_t end = start;
    while (end < text_.size() && !is_newline(text_[end])) ++end;
    if (end - start > kMaxLineLength) fail(line_, "line longer than 4 MiB");
    line = std::string_view(text_).substr(start, end - start);
    number = line_;
    pos_ = end;
    line_col_ += end - start;
    if (pos_ < text_.size()) end_line();
    return true;
  }
  int line() const { return line_; }

 private:
  void advance_in_line() {
    ++pos_;
    if (++line_col_ > kMaxLineLength) fail(line_, "line longer than 4 MiB");
  }
  void end_line() {
    if (text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n') ++pos_;
    ++pos_;
    ++line_;
    line_col_ = 0;
  }

  const std::string& text_;
  const std::string& where_;
  size_t pos_ = 0;
  int line_ = 1;
  size_t line_col_ = 0;
};

bool parse_double(std::string_view s, double& out) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

double number_token(Scanner& sc, const Token& t, const char* what) {
  double v = 0;
  if (!parse_double(t.text, v))
    sc.fail(t.line, std::string("expected a number for ") + what + ", found " + quoted(t.text));
  if (!std::isfinite(v)) sc.fail(t.line, std::string(what) + " is not finite: " + quoted(t.text));
  return v;
}

Vec3 parse_offset(Scanner& sc) {
  Vec3 v{};
  for (int k = 0; k < 3; ++k) v[k] = number_token(sc, sc.expect_token("an OFFSET value"), "OFFSET");
  return v;
}

Channel parse_channel_name(Scanner& sc, const Token& t) {
  const std::string n = lower(t.text);
  if (n.size() == 9 && n.substr(1) == "position" && n[0] >= 'x' && n[0] <= 'z') return {false, n[0] - 'x'};
  if (n.size() == 9 && n.substr(1) == "rotation" && n[0] >= 'x' && n[0] <= 'z') return {true, n[0] - 'x'};
  sc.fail(t.line, "unknown channel " + quoted(t.text) + " (expected [XYZ]position or [XYZ]rotation)");
}

std::vector<Channel> parse_channels(Scanner& sc, const Token& keyword) {
  Token count_tok = sc.expect_token("the CHANNELS count");
  double count = number_token(sc, count_tok, "CHANNELS count");
  if (count != std::floor(count) || count < 0 || count > 6)
    sc.fail(count_tok.line, "CHANNELS count must be an integer 0..6, found " + quoted(count_tok.text));
  std::vector<Channel> channels;
  for (int k = 0; k < static_cast<int>(count); ++k) {
    Token t = sc.expect_token("a channel name");
    Channel c = parse_channel_name(sc, t);
    for (const Channel& o : channels)
      if (o.rotation == c.rotation && o.axis == c.axis) sc.fail(t.line, "duplicate channel " + quoted(t.text));
    channels.push_back(c);
  }
  return channels;
}

// "JOINT Left Arm {" -> "Left Arm": the rest of the line up to an opening brace.
std::string parse_joint_name(Scanner& sc, const Token& keyword) {
  std::string name;
  while (sc.token_on_this_line()) {
    Token t = sc.expect_token("a joint name");
    if (t.text == "{") {
      if (name.empty()) sc.fail(t.line, "missing joint name");
      return name;  // the caller's brace check sees it consumed
    }
    if (!name.empty()) name += ' ';
    name.append(t.text);
    if (name.size() > kMaxTokenLength) sc.fail(t.line, "joint name longer than 1024 characters");
  }
  if (name.empty()) sc.fail(keyword.line, "missing joint name after " + std::string(keyword.text));
  Token brace = sc.expect_token("'{'");
  if (brace.text != "{")
    sc.fail(brace.line, "expected '{' after joint " + quoted(name) + ", found " + quoted(brace.text));
  return name;
}

void parse_end_site(Scanner& sc, JointDecl& joint, const Token& end_tok) {
  Token site = sc.expect_token("'Site'");
  if (lower(site.text) != "site") sc.fail(site.line, "expected 'End Site', found 'End " + std::string(site.text) + "'");
  if (joint.has_end_site) sc.fail(end_tok.line, "joint " + quoted(joint.name) + " has more than one End Site");
  Token open = sc.expect_token("'{'");
  if (open.text != "{") sc.fail(open.line, "expected '{' after End Site, found " + quoted(open.text));
  bool have_offset = false;
  while (true) {
    Token t = sc.expect_token("'}' closing the End Site");
    if (t.text == "}") break;
    if (lower(t.text) != "offset") sc.fail(t.line, "unexpected " + quoted(t.text) + " in End Site");
    if (have_offset) sc.fail(t.line, "End Site has more than one OFFSET");
    joint.end_site = parse_offset(sc);
    have_offset = true;
  }
  if (!have_offset) sc.fail(end_tok.line, "End Site without OFFSET");
  joint.has_end_site = true;
}

// Parses from after "HIERARCHY" up to and including the root's closing brace (no recursion).
std::vector<JointDecl> parse_hierarchy(Scanner& sc) {
  Token root = sc.expect_token("ROOT");
  if (lower(root.text) != "root") sc.fail(root.line, "expected ROOT, found " + quoted(root.text));
  std::vector<JointDecl> joints;
  std::vector<int> open;  // stack of joints whose '{' is not closed yet
  std::vector<bool> seen_offset, seen_channels;
  auto add_joint = [&](const Token& keyword, int parent) {
    if (static_cast<int>(joints.size()) >= kMaxJoints) sc.fail(keyword.line, "more than 1024 joints");
    JointDecl j;
    j.name = parse_joint_name(sc, keyword);
    j.parent = parent;
    j.line = keyword.line;
    joints.push_back(std::move(j));
    seen_offset.push_back(false);
    seen_channels.push_back(false);
    open.push_back(static_cast<int>(joints.size()) - 1);
  };
  add_joint(root, -1);
  while (!open.empty()) {
    Token t = sc.expect_token("'}' closing joint " + quoted(joints[open.back()].name));
    const int cur = open.back();
    const std::string kw = lower(t.text);
    if (kw == "}") {
      if (!seen_offset[cur]) sc.fail(t.line, "joint " + quoted(joints[cur].name) + " has no OFFSET");
      open.pop_back();
    } else if (kw == "offset") {
      if (seen_offset[cur]) sc.fail(t.line, "joint " + quoted(joints[cur].name) + " has more than one OFFSET");
      joints[cur].offset = parse_offset(sc);
      seen_offset[cur] = true;
    } else if (kw == "channels") {
      if (seen_channels[cur]) sc.fail(t.line, "joint " + quoted(joints[cur].name) + " has more than one CHANNELS");
      joints[cur].channels = parse_channels(sc, t);
      seen_channels[cur] = true;
    } else if (kw == "joint") {
      add_joint(t, cur);
    } else if (kw == "end") {
      parse_end_site(sc, joints[cur], t);
    } else if (kw == "root") {
      sc.fail(t.line, "ROOT inside a joint");
    } else {
      sc.fail(t.line, "unexpected " + quoted(t.text) + " in joint " + quoted(joints[cur].name));
    }
  }
  return joints;
}

// "Frames: 128" / "Frames:128" / "Frame Time: 0.0333" -> the value token.
Token header_value(Scanner& sc, std::vector<std::string_view> words) {
  Token t;
  for (size_t k = 0; k < words.size(); ++k) {
    t = sc.expect_token(std::string(words.back()));
    std::string w = lower(t.text);
    const std::string want = lower(words[k]);
    if (w == want) continue;
    if (k + 1 == words.size() && w.size() > want.size() && w.compare(0, want.size(), want) == 0) {
      t.text.remove_prefix(want.size());  // "Frames:128"
      return t;
    }
    std::string expected;
    for (auto x : words) expected += (expected.empty() ? "" : " ") + std::string(x);
    sc.fail(t.line, "expected '" + expected + "', found " + quoted(t.text));
  }
  return sc.expect_token("a value");
}

// Frame rates written as rounded frame times (0.0333333) snap to the intended integer rate.
double fps_from_frame_time(double dt) {
  double fps = 1.0 / dt;
  double r = std::round(fps);
  return (r >= 1 && std::abs(fps - r) < 1e-4 * r) ? r : fps;
}

struct MotionHeader {
  int64_t frames = 0;
  double frame_time = 0;
};

MotionHeader parse_motion_header(Scanner& sc) {
  Token motion = sc.expect_token("MOTION");
  if (lower(motion.text) == "root") sc.fail(motion.line, "more than one ROOT is not supported");
  if (lower(motion.text) != "motion")
    sc.fail(motion.line, "expected MOTION after the hierarchy, found " + quoted(motion.text));
  MotionHeader h;
  Token frames = header_value(sc, {"Frames:"});
  double n = 0;
  if (!parse_double(frames.text, n) || n != std::floor(n) || n < 1 || n > double(kMaxFrames))
    sc.fail(frames.line, "Frames must be an integer 1..10000000, found " + quoted(frames.text));
  h.frames = static_cast<int64_t>(n);
  Token dt = header_value(sc, {"Frame", "Time:"});
  if (!parse_double(dt.text, h.frame_time) || !std::isfinite(h.frame_time) || h.frame_time <= 1e-6 ||
      h.frame_time > 3600)
    sc.fail(dt.line, "Frame Time must be a positive number of seconds, found " + quoted(dt.text));
  if (sc.token_on_this_line()) {
    Token extra = sc.expect_token("");
    sc.fail(extra.line, "unexpected " + quoted(extra.text) + " after Frame Time");
  }
  return h;
}

// Rotation of one joint from its rotation channel values (degrees), in channel order.
struct RotationLayout {
  std::vector<int> value_index;  // where each rotation channel's value sits on a frame line
  std::string order;             // e.g. "ZXY"
  Mat3 from_values(const std::vector<double>& v) const {
    if (order.size() == 3) return euler_to_matrix(order, {v[value_index[0]], v[value_index[1]], v[value_index[2]]});
    Mat3 r = identity3();
    for (size_t k = 0; k < order.size(); ++k)
      r = matmul(r, axis_rotation(order[k] - 'X', v[value_index[k]] * M_PI / 180.0));
    return r;
  }
};

struct PositionLayout {
  int value_index[3] = {-1, -1, -1};
  Vec3 from_values(const std::vector<double>& v, const Vec3& fallback) const {
    Vec3 p = fallback;
    for (int k = 0; k < 3; ++k)
      if (value_index[k] >= 0) p[k] = v[value_index[k]];
    return p;
  }
};

// Values of one frame line, checked.
void parse_frame_line(Scanner& sc, std::string_view line, int number, size_t expected, std::vector<double>& out) {
  out.clear();
  size_t p = 0, found = 0;
  while (p < line.size()) {
    while (p < line.size() && is_space(line[p])) ++p;
    if (p >= line.size()) break;
    size_t s = p;
    while (p < line.size() && !is_space(line[p])) ++p;
    std::string_view tok = line.substr(s, p - s);
    if (++found > expected) continue;  // counted for the message below
    double v = 0;
    if (!parse_double(tok, v))
      sc.fail(number, "value " + std::to_string(out.size() + 1) + " is not a number: " + quoted(tok));
    if (!std::isfinite(v))
      sc.fail(number, "value " + std::to_string(out.size() + 1) + " is not finite: " + quoted(tok));
    out.push_back(v);
  }
  if (found != expected)
    sc.fail(number, "expected " + std::to_string(expected) + " channel values, found " + std::to_string(found));
}

bool blank(std::string_view line) {
  return std::all_of(line.begin(), line.end(), [](char c) { return is_space(c); });
}

// A static root (zero position and rotation on every frame) can be dropped when it has exactly
// one child joint (and no End Site): that child becomes the root.
bool has_one_child_joint(const JointDecl& root, const std::vector<JointDecl>& joints) {
  int children = 0;
  for (const JointDecl& j : joints) children += j.parent == 0;
  return children == 1 && !root.has_end_site;
}

}  // namespace

BvhClip parse_bvh(const std::string& text, const std::string& where, const BvhReadOptions& opt) {
  check_input(std::isfinite(opt.metres_per_unit) && opt.metres_per_unit > 0, where, "metres_per_unit must be positive");
  Scanner sc(text, where);
  Token head;
  if (!sc.next_token(head)) fail_input(where, "empty file, expected HIERARCHY");
  if (lower(head.text) != "hierarchy") sc.fail(head.line, "expected HIERARCHY, found " + quoted(head.text));
  std::vector<JointDecl> joints = parse_hierarchy(sc);
  const MotionHeader header = parse_motion_header(sc);

  // Value layout of a frame line.
  size_t n_values = 0;
  std::vector<RotationLayout> rot(joints.size());
  std::vector<PositionLayout> pos(joints.size());
  for (size_t j = 0; j < joints.size(); ++j) {
    for (const Channel& c : joints[j].channels) {
      if (c.rotation) {
        rot[j].value_index.push_back(static_cast<int>(n_values));
        rot[j].order += static_cast<char>('X' + c.axis);
      } else {
        pos[j].value_index[c.axis] = static_cast<int>(n_values);
      }
      ++n_values;
    }
  }

  const int J = static_cast<int>(joints.size());
  check_input(n_values > 0, where, "no joint has CHANNELS, so there is no motion");
  // Memory stays proportional to the input even for joints without channels (fuzz-safety).
  if (double(header.frames) * J > double(text.size()) / 2 + 100000)
    fail_input(where, std::to_string(header.frames) + " frames x " + std::to_string(J) +
                          " joints is more than a file of " + std::to_string(text.size()) + " bytes can hold");
  std::vector<Mat3> rotations;
  std::vector<Vec3> root_positions, child_positions;  // joint 0's, and joint 1's in case joint 0 is dropped
  std::vector<Vec3> first_positions(J);
  bool root_moves = false;

  std::vector<double> values;
  std::string_view line;
  int number = 0;
  int64_t frame = 0;
  while (sc.next_line(line, number)) {
    if (blank(line)) continue;
    if (frame >= header.frames)
      sc.fail(number, "more frame lines than the " + std::to_string(header.frames) + " declared in Frames");
    parse_frame_line(sc, line, number, n_values, values);
    for (int j = 0; j < J; ++j) {
      rotations.push_back(rot[j].from_values(values));
      if (frame == 0) first_positions[j] = pos[j].from_values(values, joints[j].offset);
    }
    const Vec3 p0 = pos[0].from_values(values, joints[0].offset);
    root_positions.push_back(p0);
    for (int k = 0; k < 3; ++k) root_moves |= std::abs(p0[k]) > kStaticEps;
    for (int idx : rot[0].value_index) root_moves |= std::abs(values[idx]) > kStaticEps;
    if (J > 1) child_positions.push_back(pos[1].from_values(values, joints[1].offset));
    ++frame;
  }
  if (frame != header.frames)
    fail_input(where, "truncated: Frames declares " + std::to_string(header.frames) + " frames, file has " +
                          std::to_string(frame));

  const bool collapse =
      ((opt.collapse_static_root && !root_moves) || opt.collapse_moving_root) && has_one_child_joint(joints[0], joints);
  const int first = collapse ? 1 : 0;

  BvhClip clip;
  Skeleton& sk = clip.skeleton;
  sk.up_axis = 1;
  sk.metres_per_unit = opt.metres_per_unit;
  for (int j = first; j < J; ++j) {
    sk.names.push_back(joints[j].name);
    sk.parents.push_back(j == first ? -1 : joints[j].parent - first);
    // Non-root position channels replace the OFFSET; a Skeleton keeps their first frame.
    sk.offsets.push_back(j == first ? joints[j].offset : first_positions[j]);
    sk.end_sites.push_back(joints[j].end_site);
    sk.has_end_site.push_back(joints[j].has_end_site);
  }
  sk.validate(where);

  Motion& m = clip.motion;
  m.fps = fps_from_frame_time(header.frame_time);
  m.n_frames = static_cast<int>(frame);
  m.n_joints = J - first;
  if (!collapse) {
    m.rotations = std::move(rotations);
    m.root_positions = std::move(root_positions);
  } else {  // joint 1, the root's only child, becomes the root: compose the two transforms
    m.rotations.reserve(size_t(frame) * m.n_joints);
    m.root_positions.resize(size_t(frame));
    for (int64_t f = 0; f < frame; ++f) {
      const Mat3& r_root = rotations[size_t(f) * J];
      m.root_positions[f] = add(root_positions[f], apply(r_root, child_positions[f]));
      m.rotations.push_back(matmul(r_root, rotations[size_t(f) * J + 1]));
      m.rotations.insert(m.rotations.end(), rotations.begin() + f * J + 2, rotations.begin() + (f + 1) * J);
    }
  }
  return clip;
}

BvhClip read_bvh(const std::string& path, const BvhReadOptions& opt) { return parse_bvh(read_file(path), path, opt); }

namespace {

void check_rotation_order(const std::string& order) {
  std::string s = order;
  std::sort(s.begin(), s.end());
  if (s != "XYZ") fail_input("BVH writer", "rotation order must be a permutation of XYZ, got " + quoted(order));
}

void append_number(std::string& out, double v) {
  char buf[32];
  if (v == 0) v = 0;  // no "-0"
  int n = std::snprintf(buf, sizeof buf, "%.10g", v);
  out.append(buf, size_t(n));
}

void append_vec(std::string& out, const Vec3& v) {
  for (int k = 0; k < 3; ++k) {
    out += ' ';
    append_number(out, v[k]);
  }
}

// Joints in depth-first order (children in index order): the order BVH lists them in.
std::vector<int> depth_first_order(const Skeleton& sk, std::vector<std::vector<int>>& children) {
  const int J = sk.n_joints();
  children.assign(J, {});
  for (int j = 1; j < J; ++j) children[sk.parents[j]].push_back(j);
  std::vector<int> order, stack{0};
  while (!stack.empty()) {
    int j = stack.back();
    stack.pop_back();
    order.push_back(j);
    for (auto it = children[j].rbegin(); it != children[j].rend(); ++it) stack.push_back(*it);
  }
  return order;
}

}  // namespace

std::string format_bvh(const Skeleton& skeleton, const Motion& motion, const std::string& rotation_order) {
  skeleton.validate("BVH writer");
  check_rotation_order(rotation_order);
  const int J = skeleton.n_joints();
  check_input(J >= 1, "BVH writer", "skeleton has no joints");
  check_input(motion.n_joints == J, "BVH writer",
              "motion has " + std::to_string(motion.n_joints) + " joints, skeleton " + std::to_string(J));
  check_input(motion.n_frames >= 1, "BVH writer", "motion has no frames");
  for (const std::string& name : skeleton.names)
    check_input(!name.empty() && name.find_first_of("{}\r\n") == std::string::npos && !blank(name), "BVH writer",
                "joint name " + quoted(name) + " cannot be written to BVH");
  check_input(
      motion.rotations.size() == size_t(motion.n_frames) * J && motion.root_positions.size() == size_t(motion.n_frames),
      "BVH writer", "motion arrays do not match its frame and joint counts");
  check_input(std::isfinite(motion.fps) && motion.fps > 0, "BVH writer", "fps must be positive");

  std::vector<std::vector<int>> children;
  const std::vector<int> order = depth_first_order(skeleton, children);
  const std::string rot_channels = std::string(1, rotation_order[0]) + "rotation " + rotation_order[1] + "rotation " +
                                   rotation_order[2] + "rotation";
  std::string out = "HIERARCHY\n";
  // Hierarchy: walk the depth-first order, closing braces when the depth drops.
  std::vector<int> depth(J, 0);
  std::vector<int> open;
  for (int j : order) {
    if (j > 0) depth[j] = depth[skeleton.parents[j]] + 1;
    while (!open.empty() && depth[open.back()] >= depth[j]) {
      out += std::string(size_t(depth[open.back()]), '\t') + "}\n";
      open.pop_back();
    }
    const std::string ind(size_t(depth[j]), '\t');
    out += ind + (j == 0 ? "ROOT " : "JOINT ") + skeleton.names[j] + "\n" + ind + "{\n";
    // The root's position channels give its position outright; an OFFSET of 0 keeps readers that
    // add OFFSET + channels (some do) in agreement with those that replace it (Blender).
    out += ind + "\tOFFSET";
    append_vec(out, j == 0 ? Vec3{0, 0, 0} : skeleton.offsets[j]);
    out += "\n" + ind + "\tCHANNELS " + (j == 0 ? "6 Xposition Yposition Zposition " : "3 ") + rot_channels + "\n";
    if (children[j].empty()) {  // every leaf gets an End Site: some importers require one
      out += ind + "\tEnd Site\n" + ind + "\t{\n" + ind + "\t\tOFFSET";
      append_vec(out, skeleton.has_end_site[j] ? skeleton.end_sites[j] : Vec3{0, 0, 0});
      out += "\n" + ind + "\t}\n";
    }
    open.push_back(j);
  }
  while (!open.empty()) {
    out += std::string(size_t(depth[open.back()]), '\t') + "}\n";
    open.pop_back();
  }

  out += "MOTION\nFrames: " + std::to_string(motion.n_frames) + "\nFrame Time: ";
  append_number(out, 1.0 / motion.fps);
  out += "\n";
  for (int f = 0; f < motion.n_frames; ++f) {
    const Vec3& p = motion.root_positions[size_t(f)];
    for (int k = 0; k < 3; ++k) {
      check_input(std::isfinite(p[k]), "BVH writer", "non-finite root position at frame " + std::to_string(f));
      append_number(out, p[k]);
      out += ' ';
    }
    for (size_t i = 0; i < order.size(); ++i) {
      Vec3 e = matrix_to_euler(rotation_order, motion.rotation(f, order[i]));
      for (int k = 0; k < 3; ++k) {
        check_input(std::isfinite(e[k]), "BVH writer", "non-finite rotation at frame " + std::to_string(f));
        append_number(out, e[k]);
        if (k < 2 || i + 1 < order.size()) out += ' ';
      }
    }
    out += '\n';
  }
  return out;
}

void write_bvh(const std::string& path, const Skeleton& skeleton, const Motion& motion,
               const std::string& rotation_order) {
  write_file_atomic(path, format_bvh(skeleton, motion, rotation_order));
}

}  // namespace pcmdm
