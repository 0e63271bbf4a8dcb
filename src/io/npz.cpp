// .npz archives: a zip of "<name>.npy" members (numpy.savez / savez_compressed), read with libzip
// from memory. Members are size-checked before they are inflated, so a hostile archive cannot make
// us allocate more than kMaxTotalBytes.
#include <zip.h>

#include <memory>

#include "io/npy.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {

namespace {

constexpr uint64_t kMaxTotalBytes = uint64_t(4) << 30;  // 4 GiB uncompressed in all
// Deflate expands at most ~1032:1, so a member claiming more than this per compressed byte lies;
// refusing it keeps a 100-byte archive from asking for gigabytes.
constexpr uint64_t kMaxInflateRatio = 1040;
const std::string kSuffix = ".npy";

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
struct ZipFileCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};
using ZipPtr = std::unique_ptr<zip_t, ZipCloser>;
using ZipFilePtr = std::unique_ptr<zip_file_t, ZipFileCloser>;

ZipPtr open_zip_from_memory(const std::string& bytes, const std::string& where) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* src = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &error);
  if (!src) {
    const std::string msg = zip_error_strerror(&error);
    zip_error_fini(&error);
    fail_internal(where + ": zip buffer: " + msg);
  }
  zip_t* z = zip_open_from_source(src, ZIP_RDONLY | ZIP_CHECKCONS, &error);
  if (!z) {
    const std::string msg = zip_error_strerror(&error);
    zip_source_free(src);
    zip_error_fini(&error);
    fail_input(where, "not a valid .npz (zip) archive: " + msg);
  }
  zip_error_fini(&error);
  return ZipPtr(z);
}

std::string read_member(zip_t* z, zip_uint64_t index, uint64_t size, const std::string& where) {
  ZipFilePtr f(zip_fopen_index(z, index, 0));
  if (!f) fail_input(where, std::string("cannot open archive member: ") + zip_strerror(z));
  std::string bytes(size, '\0');
  uint64_t done = 0;
  while (done < size) {
    const zip_int64_t n = zip_fread(f.get(), bytes.data() + done, size - done);
    if (n < 0) fail_input(where, std::string("corrupt archive member: ") + zip_file_strerror(f.get()));
    if (n == 0) break;
    done += uint64_t(n);
  }
  check_input(done == size, where,
              "archive member is shorter (" + std::to_string(done) + " bytes) than its stated size (" +
                  std::to_string(size) + " bytes)");
  char extra;
  check_input(zip_fread(f.get(), &extra, 1) == 0, where, "archive member is longer than its stated size");
  return bytes;
}

}  // namespace

std::map<std::string, NpyArray> parse_npz(const std::string& bytes, const std::string& where) {
  ZipPtr z = open_zip_from_memory(bytes, where);
  const zip_int64_t n = zip_get_num_entries(z.get(), 0);
  std::map<std::string, NpyArray> out;
  uint64_t total = 0;
  for (zip_int64_t i = 0; i < n; ++i) {
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(z.get(), zip_uint64_t(i), 0, &st) != 0 || !(st.valid & ZIP_STAT_NAME) ||
        !(st.valid & ZIP_STAT_SIZE) || !(st.valid & ZIP_STAT_COMP_SIZE))
      fail_input(where, "cannot read the directory entry of member " + std::to_string(i));
    const std::string name = st.name;
    if (name.size() <= kSuffix.size() || name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0)
      continue;  // not an array (numpy keeps such members as raw bytes; we have no use for them)
    const std::string key = name.substr(0, name.size() - kSuffix.size());
    const std::string member_where = where + ":" + name;
    check_input(st.size <= kMaxTotalBytes - total, member_where,
                "archive members exceed the 4 GiB limit on uncompressed size");
    check_input(st.comp_size <= bytes.size() && st.size <= (st.comp_size + 64) * kMaxInflateRatio, member_where,
                "stated size of " + std::to_string(st.size) + " bytes from " + std::to_string(st.comp_size) +
                    " compressed bytes is impossible (corrupt archive)");
    total += st.size;
    check_input(out.count(key) == 0, member_where, "duplicate archive member");
    out.emplace(key, parse_npy(read_member(z.get(), zip_uint64_t(i), st.size, member_where), member_where));
  }
  return out;
}

std::map<std::string, NpyArray> read_npz(const std::string& path) { return parse_npz(read_file(path), path); }

std::string serialize_npz(const std::map<std::string, NpyArray>& arrays) {
  // libzip writes nothing for an empty archive; an empty zip is just its end-of-directory record.
  if (arrays.empty()) return std::string("PK\x05\x06", 4) + std::string(18, '\0');
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* buffer = zip_source_buffer_create(nullptr, 0, 0, &error);
  if (!buffer) fail_internal(std::string("npz: zip buffer: ") + zip_error_strerror(&error));
  zip_source_keep(buffer);  // survives zip_close, which writes the archive into it
  zip_t* z = zip_open_from_source(buffer, ZIP_TRUNCATE, &error);
  if (!z) {
    zip_source_free(buffer);
    fail_internal(std::string("npz: zip open: ") + zip_error_strerror(&error));
  }
  std::vector<std::string> members;  // libzip reads the bytes at zip_close
  members.reserve(arrays.size());
  for (const auto& [name, array] : arrays) {
    members.push_back(serialize_npy(array));
    zip_source_t* s = zip_source_buffer(z, members.back().data(), members.back().size(), 0);
    const zip_int64_t idx = s ? zip_file_add(z, (name + kSuffix).c_str(), s, ZIP_FL_ENC_UTF_8) : -1;
    if (idx < 0) {
      if (s) zip_source_free(s);
      const std::string msg = zip_strerror(z);
      zip_discard(z);
      zip_source_free(buffer);
      fail_internal("npz: adding " + name + ": " + msg);
    }
    zip_set_file_compression(z, zip_uint64_t(idx), ZIP_CM_STORE, 0);
  }
  if (zip_close(z) != 0) {
    const std::string msg = zip_strerror(z);
    zip_discard(z);
    zip_source_free(buffer);
    fail_internal("npz: writing archive: " + msg);
  }
  std::string out;
  if (zip_source_open(buffer) == 0) {
    zip_source_seek(buffer, 0, SEEK_END);
    const zip_int64_t size = zip_source_tell(buffer);
    zip_source_seek(buffer, 0, SEEK_SET);
    out.resize(size > 0 ? size_t(size) : 0);
    const zip_int64_t got = out.empty() ? 0 : zip_source_read(buffer, out.data(), out.size());
    zip_source_close(buffer);
    if (got != static_cast<zip_int64_t>(out.size())) out.clear();
  }
  zip_source_free(buffer);
  if (out.empty()) fail_internal("npz: could not read back the written archive");
  return out;
}

void write_npz(const std::string& path, const std::map<std::string, NpyArray>& arrays) {
  write_file_atomic(path, serialize_npz(arrays));
}

}  // namespace pcmdm
