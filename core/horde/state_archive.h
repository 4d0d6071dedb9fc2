// Checkpoint files: a small binary archive of the per-run state (weights, traces, RNG states,
// counters) that a run writes at an interval and `horde run --resume` reads back, so that the
// resumed run continues bit-identically. Layout (little-endian, as the machine writes it):
//   bytes 0..7   magic "HORDECKP"
//   8..11        format version (kStateFormatVersion)
//   12..15       sizeof(Real) of the build that wrote it (4 or 8)
//   16..23       config hash (the run's resolved config; a checkpoint only resumes its own run)
//   24..31       payload bytes P
//   32..32+P     payload: sections (a tag string each), PODs, vectors, strings, sparse blocks
//   last 8       checksum of the header and the payload
// A writer writes FILE.tmp and renames it over FILE in commit(), so a crash mid-write leaves
// the previous checkpoint intact. A reader checks the header, the size and the checksum
// before any value is read, so a truncated, foreign or corrupted file is rejected (with
// CheckpointError naming the file and the byte) before anything is restored from it.
//
// Classes with per-run state expose `void save(StateWriter&) const` and
// `void load(StateReader&)`; they list their members once in a `fields(self, archive)`
// template that both call, with archive.io(member) writing or reading, so that save and load
// cannot drift apart. load() expects an object constructed with the same parameters.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/banks/zeroed_array.h"
#include "core/real.h"
#include "core/rng.h"

namespace horde {

inline constexpr std::uint32_t kStateFormatVersion = 1;  // bumped whenever the payload layout changes

// A checkpoint that cannot be written or read: what() is "FILE: what is wrong".
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A 64-bit checksum of a byte stream, independent of how the stream is cut into pieces.
class Checksum {
 public:
  void add(const void* data, std::size_t bytes) noexcept;  // appends bytes
  std::uint64_t value() const noexcept;                      // of everything added so far

 private:
  void word(std::uint64_t w) noexcept;  // mixes one 8-byte word
  std::uint64_t h_ = 0x6a09e667f3bcc908ull;
  std::uint64_t total_ = 0;             // bytes added
  unsigned char tail_[8] = {};          // bytes of an incomplete word
  std::size_t tail_size_ = 0;
};

// Writes one checkpoint file (see the file comment).
class StateWriter {
 public:
  // Creates FILE.tmp; CheckpointError if it cannot.
  StateWriter(std::filesystem::path path, std::uint64_t config_hash);
  ~StateWriter();  // removes FILE.tmp unless commit() succeeded
  StateWriter(const StateWriter&) = delete;
  StateWriter& operator=(const StateWriter&) = delete;

  static constexpr bool loading = false;  // fields() templates may branch on it

  void section(std::string_view name);            // a tag the reader checks (names what follows)
  void bytes(const void* data, std::size_t size);  // raw bytes
  template <class T>
  void io(const T& value) {  // one trivially copyable value (no padding: scalars and enums)
    static_assert((std::is_trivially_copyable_v<T> && std::has_unique_object_representations_v<T>) ||
                      std::is_floating_point_v<T>,
                  "io() writes scalars; write a struct member by member");
    bytes(&value, sizeof(T));
  }
  void io(const bool& value) { io(static_cast<std::uint8_t>(value)); }  // as one byte
  void io(const std::string& text);                                     // length and characters
  void io(const Rng& rng);                                              // the generator's whole state
  template <class T, class Allocator>
  void io(const std::vector<T, Allocator>& values) {  // size, then the values (scalars)
    io(static_cast<std::uint64_t>(values.size()));
    bytes(values.data(), values.size() * sizeof(T));
  }
  // Large mostly-zero arrays: only blocks of kSparseBlock values with a non-zero bit are written.
  template <class T>
  void sparse(const std::vector<T>& values) { sparse_block(values.data(), values.size(), sizeof(T)); }
  template <class T>
  void sparse(std::span<T> values) { sparse_block(values.data(), values.size(), sizeof(T)); }  // the same layout
  // A ZeroedArray: only its resident pages (mincore) with a non-zero bit, so untouched memory
  // is neither read nor written.
  template <class T>
  void io(const ZeroedArray<T>& array) { zeroed(array.data(), array.size(), sizeof(T)); }

  template <class T>
  void object(const T& part) { part.save(*this); }  // a member with its own save()

  // Writes the checksum, syncs FILE.tmp to disk and renames it to FILE; CheckpointError on failure.
  void commit();
  std::uint64_t position() const noexcept { return 32 + payload_; }  // bytes written so far

 private:
  void sparse_block(const void* data, std::size_t count, std::size_t size);
  void zeroed(const void* data, std::size_t count, std::size_t size);
  [[noreturn]] void fail(const std::string& what) const;

  std::filesystem::path path_, temp_;
  std::uint64_t config_hash_;
  std::FILE* file_ = nullptr;
  Checksum payload_sum_;
  std::uint64_t payload_ = 0;  // payload bytes written
  bool committed_ = false;
};

// Reads one checkpoint file, verified whole at construction.
class StateReader {
 public:
  // Opens and verifies FILE: magic, version, Real size, config hash, size and checksum.
  // CheckpointError naming the file and what is wrong otherwise.
  StateReader(std::filesystem::path path, std::uint64_t expected_config_hash);
  // The config hash recorded in FILE's header (after the magic and version are checked).
  static std::uint64_t config_hash_of(const std::filesystem::path& path);

  static constexpr bool loading = true;

  void section(std::string_view name);      // CheckpointError unless the next tag is `name`
  void bytes(void* data, std::size_t size);  // CheckpointError past the payload's end
  template <class T>
  void io(T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "io() reads scalars");
    bytes(&value, sizeof(T));
  }
  void io(bool& value);
  void io(std::string& text);
  void io(Rng& rng);
  template <class T, class Allocator>
  void io(std::vector<T, Allocator>& values) {  // resized in place (its capacity kept)
    values.resize(count(sizeof(T)));
    bytes(values.data(), values.size() * sizeof(T));
  }
  template <class T>
  void sparse(std::vector<T>& values) { sparse_block(values.data(), values.size(), sizeof(T)); }
  template <class T>
  void sparse(std::span<T> values) { sparse_block(values.data(), values.size(), sizeof(T)); }  // size as saved
  template <class T>
  void io(ZeroedArray<T>& array) { zeroed(array.data(), array.size(), sizeof(T)); }

  template <class T>
  void object(T& part) { part.load(*this); }  // a member with its own load()

  // A size written with the state, which must equal what this object was built with.
  void expect(std::uint64_t actual, std::string_view what);
  void finish();  // CheckpointError unless the whole payload was read
  std::uint64_t position() const noexcept { return position_; }  // byte offset of the next read
  const std::filesystem::path& path() const noexcept { return path_; }
  [[noreturn]] void fail(const std::string& what) const;  // CheckpointError "FILE: byte N: what"

 private:
  std::uint64_t count(std::size_t element_size);  // a vector's size, checked against the bytes left
  void sparse_block(void* data, std::size_t count, std::size_t size);
  void zeroed(void* data, std::size_t count, std::size_t size);

  std::filesystem::path path_;
  std::ifstream in_;
  std::uint64_t position_ = 0;  // file offset of the next byte
  std::uint64_t end_ = 0;       // file offset of the checksum (end of the payload)
};

inline constexpr std::size_t kSparseBlock = 1024;  // values per block of StateWriter::sparse

}  // namespace horde
