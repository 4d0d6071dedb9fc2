#include "core/horde/state_archive.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <sstream>

namespace horde {
namespace {

constexpr std::array<char, 8> kMagic = {'H', 'O', 'R', 'D', 'E', 'C', 'K', 'P'};
constexpr std::uint64_t kHeaderBytes = 32;
constexpr std::uint64_t kTrailerBytes = 8;
constexpr std::uint64_t kEndOfBlocks = ~std::uint64_t{0};  // ends a list of sparse blocks or pages
constexpr std::size_t kPage = 4096;                        // page granularity of ZeroedArray blocks
constexpr std::size_t kRngBytes = 41;                      // xoshiro state (32), spare normal (8), its flag (1)

static_assert(std::is_trivially_copyable_v<Rng> && sizeof(Rng) == 48,
              "the checkpoint stores Rng as its 41 state bytes: update io(Rng) if its layout changes");

struct Header {
  std::uint32_t version = 0, real_size = 0;
  std::uint64_t config_hash = 0, payload = 0;
};

void put_u32(unsigned char* p, std::uint32_t v) { std::memcpy(p, &v, 4); }
void put_u64(unsigned char* p, std::uint64_t v) { std::memcpy(p, &v, 8); }
std::uint32_t get_u32(const unsigned char* p) { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
std::uint64_t get_u64(const unsigned char* p) { std::uint64_t v; std::memcpy(&v, p, 8); return v; }

std::array<unsigned char, kHeaderBytes> encode_header(const Header& h) {
  std::array<unsigned char, kHeaderBytes> out{};
  std::memcpy(out.data(), kMagic.data(), kMagic.size());
  put_u32(out.data() + 8, h.version);
  put_u32(out.data() + 12, h.real_size);
  put_u64(out.data() + 16, h.config_hash);
  put_u64(out.data() + 24, h.payload);
  return out;
}

// The file's checksum: the header's bytes, then the payload's checksum.
std::uint64_t file_checksum(const std::array<unsigned char, kHeaderBytes>& header, std::uint64_t payload_sum) {
  Checksum c;
  c.add(header.data(), header.size());
  c.add(&payload_sum, sizeof payload_sum);
  return c.value();
}

std::string hex(std::uint64_t x) {
  std::ostringstream out;
  out << std::hex << x;
  return out.str();
}

const char* real_name(std::uint32_t size) { return size == 4 ? "float32" : size == 8 ? "float64" : "unknown"; }

bool all_zero(const unsigned char* p, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k)
    if (p[k] != 0) return false;
  return true;
}

// Reads and checks the header of `path` (not the config hash); `in` is left after it.
Header read_header(const std::filesystem::path& path, std::ifstream& in, std::uint64_t& file_size) {
  if (!in) throw CheckpointError(path.string() + ": cannot open the checkpoint");
  in.seekg(0, std::ios::end);
  file_size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  std::array<unsigned char, kHeaderBytes> raw{};
  in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(std::min<std::uint64_t>(file_size, kHeaderBytes)));
  if (file_size < kMagic.size() || std::memcmp(raw.data(), kMagic.data(), kMagic.size()) != 0)
    throw CheckpointError(path.string() + ": not a Horde checkpoint (no HORDECKP magic at byte 0)");
  if (file_size < kHeaderBytes)
    throw CheckpointError(path.string() + ": truncated at byte " + std::to_string(file_size) + " (inside the " +
                          std::to_string(kHeaderBytes) + "-byte header)");
  Header h{get_u32(raw.data() + 8), get_u32(raw.data() + 12), get_u64(raw.data() + 16), get_u64(raw.data() + 24)};
  if (h.version != kStateFormatVersion)
    throw CheckpointError(path.string() + ": checkpoint format version " + std::to_string(h.version) +
                          ", this build reads version " + std::to_string(kStateFormatVersion));
  if (h.real_size != sizeof(Real))
    throw CheckpointError(path.string() + ": written by a " + real_name(h.real_size) + " build, this build is " +
                          real_name(sizeof(Real)));
  const std::uint64_t expected = kHeaderBytes + h.payload + kTrailerBytes;
  if (h.payload > file_size || file_size < expected)
    throw CheckpointError(path.string() + ": truncated at byte " + std::to_string(file_size) + " (the header says " +
                          std::to_string(expected) + " bytes)");
  if (file_size > expected)
    throw CheckpointError(path.string() + ": " + std::to_string(file_size - expected) +
                          " unexpected bytes after the checksum at byte " + std::to_string(expected));
  return h;
}

}  // namespace

// ---- Checksum ----

void Checksum::word(std::uint64_t w) noexcept {
  h_ = std::rotl((h_ ^ w) * 0x9e3779b97f4a7c15ull, 29) * 0xbf58476d1ce4e5b9ull;
}

void Checksum::add(const void* data, std::size_t bytes) noexcept {
  const auto* p = static_cast<const unsigned char*>(data);
  total_ += bytes;
  if (tail_size_ > 0) {  // complete a pending word first
    const std::size_t take = std::min<std::size_t>(8 - tail_size_, bytes);
    std::memcpy(tail_ + tail_size_, p, take);
    tail_size_ += take;
    p += take;
    bytes -= take;
    if (tail_size_ < 8) return;
    std::uint64_t w;
    std::memcpy(&w, tail_, 8);
    word(w);
    tail_size_ = 0;
  }
  for (; bytes >= 8; bytes -= 8, p += 8) {
    std::uint64_t w;
    std::memcpy(&w, p, 8);
    word(w);
  }
  std::memcpy(tail_, p, bytes);  // bytes < 8
  tail_size_ = bytes;
}

std::uint64_t Checksum::value() const noexcept {
  Checksum c = *this;
  std::uint64_t w = 0;
  std::memcpy(&w, c.tail_, c.tail_size_);
  c.word(w);
  c.word(c.total_);
  std::uint64_t x = c.h_;  // splitmix64 finaliser
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// ---- StateWriter ----

StateWriter::StateWriter(std::filesystem::path path, std::uint64_t config_hash)
    : path_(std::move(path)), temp_(path_.string() + ".tmp"), config_hash_(config_hash) {
  file_ = std::fopen(temp_.c_str(), "wb");
  if (!file_) fail("cannot create " + temp_.string());
  static char unused[kHeaderBytes] = {};
  if (std::fwrite(unused, 1, kHeaderBytes, file_) != kHeaderBytes) fail("cannot write the header");
}

StateWriter::~StateWriter() {
  if (file_) std::fclose(file_);
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void StateWriter::fail(const std::string& what) const { throw CheckpointError(path_.string() + ": " + what); }

void StateWriter::bytes(const void* data, std::size_t size) {
  if (size == 0) return;
  if (std::fwrite(data, 1, size, file_) != size) fail("write failed (disk full?)");
  payload_sum_.add(data, size);
  payload_ += size;
}

void StateWriter::section(std::string_view name) { io(std::string(name)); }

void StateWriter::io(const std::string& text) {
  io(static_cast<std::uint64_t>(text.size()));
  bytes(text.data(), text.size());
}

void StateWriter::io(const Rng& rng) {
  unsigned char raw[sizeof(Rng)];
  std::memcpy(raw, &rng, sizeof(Rng));
  bytes(raw, kRngBytes);  // the padding after the flag is left out: files are byte-for-byte reproducible
}

void StateWriter::sparse_block(const void* data, std::size_t count, std::size_t size) {
  io(static_cast<std::uint64_t>(count));
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t b = 0; b * kSparseBlock < count; ++b) {
    const std::size_t n = std::min(kSparseBlock, count - b * kSparseBlock) * size;
    const unsigned char* block = p + b * kSparseBlock * size;
    if (all_zero(block, n)) continue;
    io(static_cast<std::uint64_t>(b));
    bytes(block, n);
  }
  io(kEndOfBlocks);
}

void StateWriter::zeroed(const void* data, std::size_t count, std::size_t size) {
  io(static_cast<std::uint64_t>(count));
  const std::size_t total = count * size, pages = (total + kPage - 1) / kPage;
  const auto system_page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  std::vector<unsigned char> resident((total + system_page - 1) / system_page, 1);
  // Pages never touched are not resident and hold zeros: skip them without reading them.
  if (data && total > 0 && mincore(const_cast<void*>(data), total, resident.data()) != 0)
    std::fill(resident.begin(), resident.end(), 1);
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t g = 0; g < pages; ++g) {
    if (!(resident[g * kPage / system_page] & 1)) continue;
    const std::size_t n = std::min(kPage, total - g * kPage);
    if (all_zero(p + g * kPage, n)) continue;
    io(static_cast<std::uint64_t>(g));
    bytes(p + g * kPage, n);
  }
  io(kEndOfBlocks);
}

void StateWriter::commit() {
  const Header h{kStateFormatVersion, sizeof(Real), config_hash_, payload_};
  const auto header = encode_header(h);
  unsigned char trailer[kTrailerBytes];
  put_u64(trailer, file_checksum(header, payload_sum_.value()));
  bool ok = std::fwrite(trailer, 1, kTrailerBytes, file_) == kTrailerBytes;
  ok = ok && std::fseek(file_, 0, SEEK_SET) == 0 && std::fwrite(header.data(), 1, header.size(), file_) == header.size();
  ok = ok && std::fflush(file_) == 0 && fsync(fileno(file_)) == 0;
  ok = std::fclose(file_) == 0 && ok;
  file_ = nullptr;
  if (!ok) fail("write failed (disk full?)");
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  if (ec) fail("cannot rename " + temp_.string() + ": " + ec.message());
  committed_ = true;
}

// ---- StateReader ----

StateReader::StateReader(std::filesystem::path path, std::uint64_t expected_config_hash)
    : path_(std::move(path)), in_(path_, std::ios::binary) {
  std::uint64_t size = 0;
  const Header h = read_header(path_, in_, size);
  if (h.config_hash != expected_config_hash)
    throw CheckpointError(path_.string() + ": written by config hash " + hex(h.config_hash) + ", this config is " +
                          hex(expected_config_hash));
  // Verify the checksum before anything is restored.
  Checksum payload;
  std::vector<char> buffer(1 << 20);
  for (std::uint64_t left = h.payload; left > 0;) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(left, buffer.size()));
    in_.read(buffer.data(), static_cast<std::streamsize>(n));
    if (!in_) throw CheckpointError(path_.string() + ": read failed");
    payload.add(buffer.data(), n);
    left -= n;
  }
  unsigned char trailer[kTrailerBytes];
  in_.read(reinterpret_cast<char*>(trailer), kTrailerBytes);
  if (!in_ || get_u64(trailer) != file_checksum(encode_header(h), payload.value()))
    throw CheckpointError(path_.string() + ": checksum mismatch: the checkpoint is corrupted");
  in_.seekg(static_cast<std::streamoff>(kHeaderBytes));
  position_ = kHeaderBytes;
  end_ = kHeaderBytes + h.payload;
}

std::uint64_t StateReader::config_hash_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t size = 0;
  return read_header(path, in, size).config_hash;
}

void StateReader::fail(const std::string& what) const {
  throw CheckpointError(path_.string() + ": byte " + std::to_string(position_) + ": " + what);
}

void StateReader::bytes(void* data, std::size_t size) {
  if (size > end_ - position_)
    fail("reading " + std::to_string(size) + " bytes past the end of the payload (the checkpoint does not match this build)");
  if (size == 0) return;
  in_.read(static_cast<char*>(data), static_cast<std::streamsize>(size));
  if (!in_) fail("read failed");
  position_ += size;
}

void StateReader::section(std::string_view name) {
  const std::uint64_t at = position_;
  std::uint64_t n = 0;
  io(n);
  std::string found;
  if (n <= 64 && n <= end_ - position_) {
    found.resize(n);
    bytes(found.data(), n);
  }
  if (found != name) {
    position_ = at;
    fail("expected the section '" + std::string(name) + "'" + (found.empty() ? "" : ", found '" + found + "'") +
         " (the checkpoint does not match this build or config)");
  }
}

void StateReader::io(bool& value) {
  std::uint8_t b = 0;
  io(b);
  if (b > 1) fail("a flag holds " + std::to_string(b) + " (expected 0 or 1)");
  value = b == 1;
}

void StateReader::io(std::string& text) {
  text.resize(count(1));
  bytes(text.data(), text.size());
}

void StateReader::io(Rng& rng) {
  unsigned char raw[sizeof(Rng)] = {};
  std::memcpy(raw, &rng, sizeof(Rng));  // keeps the padding as it is
  bytes(raw, kRngBytes);
  if (raw[kRngBytes - 1] > 1) fail("bad random generator state");
  std::memcpy(static_cast<void*>(&rng), raw, sizeof(Rng));
}

std::uint64_t StateReader::count(std::size_t element_size) {
  std::uint64_t n = 0;
  io(n);
  if (n > (end_ - position_) / element_size)
    fail("a list of " + std::to_string(n) + " values is longer than the rest of the payload");
  return n;
}

void StateReader::expect(std::uint64_t actual, std::string_view what) {
  std::uint64_t saved = 0;
  io(saved);
  if (saved != actual) {
    position_ -= sizeof saved;
    fail("the checkpoint has " + std::to_string(saved) + " " + std::string(what) + ", this run has " +
         std::to_string(actual) + " (the checkpoint does not match this config)");
  }
}

void StateReader::sparse_block(void* data, std::size_t count, std::size_t size) {
  expect(count, "values in a weight vector");
  auto* p = static_cast<unsigned char*>(data);
  std::fill(p, p + count * size, 0);
  const std::size_t blocks = (count + kSparseBlock - 1) / kSparseBlock;
  for (;;) {
    std::uint64_t b = 0;
    io(b);
    if (b == kEndOfBlocks) return;
    if (b >= blocks) fail("block " + std::to_string(b) + " out of range (" + std::to_string(blocks) + " blocks)");
    bytes(p + b * kSparseBlock * size, std::min(kSparseBlock, count - b * kSparseBlock) * size);
  }
}

void StateReader::zeroed(void* data, std::size_t count, std::size_t size) {
  expect(count, "values in a weight array");
  const std::size_t total = count * size, pages = (total + kPage - 1) / kPage;
  // Every page back to zero (and non-resident) first: MADV_DONTNEED on a private anonymous
  // mapping drops its pages, so loading costs only the pages the checkpoint holds.
  if (data && total > 0 && madvise(data, total, MADV_DONTNEED) != 0) std::memset(data, 0, total);
  auto* p = static_cast<unsigned char*>(data);
  for (;;) {
    std::uint64_t g = 0;
    io(g);
    if (g == kEndOfBlocks) return;
    if (g >= pages) fail("page " + std::to_string(g) + " out of range (" + std::to_string(pages) + " pages)");
    bytes(p + g * kPage, std::min(kPage, total - g * kPage));
  }
}

void StateReader::finish() {
  if (position_ != end_)
    fail(std::to_string(end_ - position_) + " bytes left unread (the checkpoint does not match this build)");
}

}  // namespace horde
