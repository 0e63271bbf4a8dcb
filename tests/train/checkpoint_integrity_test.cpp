#include "train/checkpoint_integrity.h"

#include <gtest/gtest.h>

#include "util/error.h"

namespace pcmdm {
namespace {

SafeTensorsFile valid_checkpoint() {
  SafeTensorsFile f;
  f.tensors["denoiser.w"] = SafeTensor::from_float({1, 2}, {2});
  f.tensors["train.step"] = SafeTensor::from_int64({4}, {});
  f.tensors["train.rng"] = SafeTensor::from_int64({1, 2, 3, 4}, {4});
  f.tensors["train.seconds"] = SafeTensor::from_double({0.5}, {});
  f.metadata["format"] = kCheckpointFormat;
  f.metadata["pcmdm.crc32"] = std::to_string(safetensors_checksum(f));
  return f;
}

std::string refusal(const SafeTensorsFile& f) {
  try {
    verify_checkpoint(f, "ck.safetensors");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    return e.what();
  }
  return "";
}

TEST(CheckpointIntegrity, ValidCheckpointPasses) { EXPECT_EQ(refusal(valid_checkpoint()), ""); }

TEST(CheckpointIntegrity, FlippedByteIsAChecksumMismatch) {
  SafeTensorsFile f = valid_checkpoint();
  f.tensors["denoiser.w"].data[1] ^= 0x10;
  EXPECT_NE(refusal(f).find("checksum mismatch"), std::string::npos);
}

// A file whose checksum matches but whose progress entries have the wrong shape used to reach
// restore_checkpoint, where .at(0) on an empty tensor threw std::out_of_range (exit 1, no file
// named); it is refused as bad input naming the entry.
TEST(CheckpointIntegrity, ProgressEntriesOfTheWrongShapeAreRefused) {
  SafeTensorsFile f = valid_checkpoint();
  f.tensors["train.step"] = SafeTensor::from_int64({}, {0});
  f.metadata["pcmdm.crc32"] = std::to_string(safetensors_checksum(f));
  EXPECT_NE(refusal(f).find("train.step"), std::string::npos);
  f = valid_checkpoint();
  f.tensors.erase("train.rng");
  f.metadata["pcmdm.crc32"] = std::to_string(safetensors_checksum(f));
  EXPECT_NE(refusal(f).find("missing tensor 'train.rng'"), std::string::npos);
}

TEST(CheckpointIntegrity, OtherSafetensorsFilesAreNotCheckpoints) {
  SafeTensorsFile f = valid_checkpoint();
  f.metadata["format"] = "pt";
  EXPECT_NE(refusal(f).find("not a pcmdm training checkpoint"), std::string::npos);
}

}  // namespace
}  // namespace pcmdm
