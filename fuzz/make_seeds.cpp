// Writes the seed corpus, fuzz/corpus/<target>/seed-*: small valid inputs of every format, made
// with the project's own writers so that they stay valid as the formats evolve.
// Usage: fuzz_make_seeds CORPUS_DIR
#include <cmath>
#include <cstdio>
#include <string>

#include "data/dataset_file.h"
#include "io/bvh.h"
#include "io/gltf.h"
#include "io/npy.h"
#include "io/safetensors.h"
#include "train/checkpoint_integrity.h"
#include "util/atomic_file.h"

using namespace pcmdm;

namespace {

std::string corpus;

void seed(const std::string& target, const std::string& name, const std::string& bytes) {
  make_directories(corpus + "/" + target);
  write_file_atomic(corpus + "/" + target + "/seed-" + name, bytes);
}

const char* kCmuBvh = R"(HIERARCHY
ROOT Hips
{
	OFFSET 0 0 0
	CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
	JOINT Spine
	{
		OFFSET 0 10 0
		CHANNELS 3 Zrotation Xrotation Yrotation
		End Site
		{
			OFFSET 0 5 0
		}
	}
	JOINT Leg
	{
		OFFSET 2 -10 0
		CHANNELS 3 Zrotation Xrotation Yrotation
		End Site
		{
			OFFSET 0 -8 0
		}
	}
}
MOTION
Frames: 3
Frame Time: 0.0333333
0 90 0 0 0 0 5 0 0 0 -5 0
1 90 0 0 10 0 5 0 0 0 -5 0
2 91 0 0 20 0 5 0 0 0 -5 0
)";

// Bandai's layout: a static joint_Root above the hips, six channels on every joint.
const char* kBandaiBvh =
    "HIERARCHY\r\nROOT joint_Root\r\n{\r\nOFFSET 0 0 0\r\n"
    "CHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation\r\n"
    "JOINT Hips {\r\nOFFSET 0 90 0\r\n"
    "CHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation\r\n"
    "End Site\r\n{\r\nOFFSET 0 10 0\r\n}\r\n}\r\n}\r\nMOTION\r\nFrames:2\r\n"
    "Frame Time: 0.008333\r\n0 0 0 0 0 0 1 90 2 3 4 5\r\n0 0 0 0 0 0 1 91 2 3 4 6\r\n";

Dataset tiny_dataset() {
  Dataset d;
  d.name = "seed";
  d.skeleton.names = {"root", "child"};
  d.skeleton.parents = {-1, 0};
  d.skeleton.offsets = {{0, 0, 0}, {0, 1, 0}};
  d.skeleton.end_sites = {{0, 0, 0}, {0, 0.5, 0}};
  d.skeleton.has_end_site = {false, true};
  d.dim = feature_dim(2);
  d.min_len = 2;
  d.max_len = 4;
  auto sample = [&](std::vector<int> lengths, Split split) {
    Sample s{"clip.bvh", split, 0, {}, {}};
    for (int n : lengths) s.segments.push_back({n, {"walk forward", "a person walks"}});
    for (int t = 0; t < s.n_frames() * d.dim; ++t) s.features.push_back(float(std::sin(0.3 * t)));
    return s;
  };
  d.clips = {sample({3}, Split::Train), sample({2}, Split::Val)};
  d.pairs = {sample({2, 3}, Split::Train)};
  d.sources = {{"clip.bvh", Split::Train, 8}};
  compute_normalisation(d);
  return d;
}

SafeTensorsFile tiny_checkpoint() {
  SafeTensorsFile f;
  f.tensors["denoiser.layer.weight"] = SafeTensor::from_float({0.5f, -1, 2, 0.25f}, {2, 2});
  f.tensors["optim.denoiser.layer.weight.step"] = SafeTensor::from_int64({3}, {});
  f.tensors["train.step"] = SafeTensor::from_int64({3}, {});
  f.tensors["train.rng"] = SafeTensor::from_int64({1, 2, 3, -4}, {4});
  f.tensors["train.seconds"] = SafeTensor::from_double({1.5}, {});
  f.metadata["format"] = kCheckpointFormat;
  f.metadata["pcmdm.config"] = R"({"train": {"steps": 4}})";
  f.metadata["pcmdm.crc32"] = std::to_string(safetensors_checksum(f));
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds CORPUS_DIR\n");
    return 2;
  }
  corpus = argv[1];

  seed("bvh", "cmu.bvh", kCmuBvh);
  seed("bvh", "bandai.bvh", kBandaiBvh);
  const BvhClip clip = parse_bvh(kCmuBvh, "seed");
  seed("bvh", "written.bvh", format_bvh(clip.skeleton, clip.motion, "XYZ"));
  seed("gltf", "cmu.glb", format_glb(clip.skeleton, clip.motion));
  Skeleton one_joint;
  one_joint.names = {"root"};
  one_joint.parents = {-1};
  one_joint.offsets = {{0, 0, 0}};
  Motion still;
  still.resize(2, 1);
  still.root_positions = {{0, 1, 0}, {0, 1, 0.1}};
  seed("gltf", "one-joint.glb", format_glb(one_joint, still));

  NpyArray unicode;
  unicode.dtype = NpyDtype::Unicode;
  unicode.string_chars = 6;
  unicode.shape = {};
  unicode.data = {'m', 0, 0, 0, 'a', 0, 0, 0, 'l', 0, 0, 0, 'e', 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  NpyArray flags;
  flags.dtype = NpyDtype::Bool;
  flags.shape = {3};
  flags.data = {1, 0, 1};
  const NpyArray poses = NpyArray::from_float({0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f}, {2, 3});
  seed("npy", "f4.npy", serialize_npy(poses));
  seed("npy", "f8-scalar.npy", serialize_npy(NpyArray::from_double({120.0}, {})));
  seed("npy", "i8.npy", serialize_npy(NpyArray::from_int64({1, -2, 3, 4}, {4, 1})));
  seed("npy", "u6.npy", serialize_npy(unicode));
  seed("npy", "b1.npy", serialize_npy(flags));
  seed("npz", "amass.npz",
       serialize_npz({{"poses", poses},
                      {"trans", NpyArray::from_float({0, 0, 0, 0, 0, 1}, {2, 3})},
                      {"mocap_framerate", NpyArray::from_double({120.0}, {})},
                      {"gender", unicode}}));
  seed("npz", "empty.npz", serialize_npz({}));

  SafeTensorsFile st;
  st.tensors["a"] = SafeTensor::from_float({1, 2, 3}, {3});
  st.tensors["b"] = SafeTensor::from_int32({7}, {});
  SafeTensor half;
  half.dtype = "F16";
  half.shape = {2};
  half.data = {0x00, 0x3c, 0x00, 0xc0};
  st.tensors["half"] = half;
  st.metadata["format"] = "pt";
  seed("safetensors", "mixed.safetensors", serialize_safetensors(st));
  seed("checkpoint", "checkpoint.safetensors", serialize_safetensors(tiny_checkpoint()));

  seed("babel_json", "train.json", R"({
 "12": {"feat_p": "CMU/01/01_01_poses.npz", "dur": 6.0, "babel_sid": 12,
  "frame_ann": {"labels": [
   {"proc_label": "walk", "raw_label": "walk forward", "start_t": 0, "end_t": 2.5},
   {"proc_label": "transition", "raw_label": "transition", "start_t": 2.4, "end_t": 3},
   {"proc_label": "wave", "raw_label": "Wave right hand", "start_t": 2.9, "end_t": 5},
   {"proc_label": "t-pose", "start_t": 5, "end_t": 6}]}},
 "13": {"feat_p": "CMU/01/01_02_poses.npz", "dur": 3.0, "frame_ann": null,
  "seq_ann": {"labels": [{"proc_label": "jump"}]}}
})");
  seed("dataset_file", "tiny.pcd", serialize_dataset(tiny_dataset()));

  seed("prompt_json", "stream.json", R"([{"text": "walk forward", "seconds": 3}, {"text": "wave", "seconds": 2.5}])");
  seed("prompt_json", "argument", "walk happily:3");
  seed("http_request", "generate",
       std::string(1, '\0') + R"({"prompts": [{"text": "walk", "seconds": 2}, {"text": "bow", "seconds": 2}],
 "sampler": "compositional", "steps": 50, "ddim": true, "seed": 3, "guidance": 2.5,
 "transition_frames": 4, "inpaint_frames": 2, "format": "bvh"})");
  seed("http_request", "session",
       std::string(1, '\1') + R"({"sampler": "inpainting", "steps": 20, "inpaint_frames": 2, "revise_frames": 4})");
  seed("http_request", "session-empty", std::string(1, '\1'));
  seed("http_request", "prompt", std::string(1, '\2') + R"({"text": "wave right hand", "seconds": 2})");
  // http_framing: the first byte picks the limits (even: small ones, odd: the server's).
  const std::string post = "POST /api/generate HTTP/1.1\r\nHost: localhost\r\nContent-Type: application/json\r\n"
                           "Content-Length: 13\r\n\r\n{\"prompts\":1}";
  seed("http_framing", "post", "\1" + post);
  seed("http_framing", "post-small-limits", std::string(1, '\0') + post);
  seed("http_framing", "get-pipelined",
       "\1GET /api/model HTTP/1.1\r\nHost: x\r\n\r\nGET /api/health HTTP/1.1\r\n\r\n");
  seed("http_framing", "expect-continue",
       "\1POST /api/sessions HTTP/1.1\r\nExpect: 100-continue\r\nContent-Length: 2\r\n\r\n{}");
  seed("http_framing", "chunked", "\1POST / HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\n0\r\n\r\n");
  return 0;
}
