// Writers of stock and extended DF3 files; files appear only when complete (npr/atomic_file.h).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <string>

#include "npr/atomic_file.h"
#include "npr/df3.h"

namespace npr {
namespace {

[[noreturn]] void fail(const std::string& name, const std::string& problem) {
  throw Df3Error(name + ": " + problem);
}

void putBE(std::vector<std::uint8_t>& out, std::uint32_t v, int width) {
  for (int b = width - 1; b >= 0; --b) out.push_back(std::uint8_t(v >> (8 * b)));
}

void putLE(std::vector<std::uint8_t>& out, std::uint32_t v, int width) {
  for (int b = 0; b < width; ++b) out.push_back(std::uint8_t(v >> (8 * b)));
}

void checkFloats(const Volume& v, const std::string& name) {
  if (v.type() != SampleType::Float32) return;
  const auto& f = v.samplesFloat();
  for (std::size_t n = 0; n < f.size(); ++n)
    if (!std::isfinite(f[n])) {
      const std::size_t nx = std::size_t(v.nx()), ny = std::size_t(v.ny());
      fail(name, std::string("cannot write a ") + (std::isnan(f[n]) ? "NaN" : "infinite") +
                     " Float sample (at x=" + std::to_string(n % nx) + " y=" +
                     std::to_string((n / nx) % ny) + " z=" + std::to_string(n / (nx * ny)) + ")");
    }
}

// The file's bytes go out in pieces of at most this many bytes (no second copy of the volume).
constexpr std::size_t kChunkBytes = std::size_t(4) << 20;

// The samples of v, encoded `width` bytes each in byte order `big`, emitted in pieces: straight
// from the volume's memory where that is already the file's encoding, else through a buffer.
void emitSamples(const Volume& v, int width, bool big, const Df3Chunk& emit) {
  const std::size_t n = v.sampleCount();
  constexpr bool kHostLittle = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;
  const void* memory = v.type() == SampleType::UInt8    ? static_cast<const void*>(v.samples8().data())
                       : v.type() == SampleType::UInt16 ? static_cast<const void*>(v.samples16().data())
                       : v.type() == SampleType::UInt32 ? static_cast<const void*>(v.samples32().data())
                                                        : static_cast<const void*>(v.samplesFloat().data());
  if (width == 1 || big != kHostLittle) {
    const std::uint8_t* bytes = static_cast<const std::uint8_t*>(memory);
    const std::size_t total = n * std::size_t(width);
    for (std::size_t at = 0; at < total; at += kChunkBytes) emit(bytes + at, std::min(kChunkBytes, total - at));
    return;
  }
  std::vector<std::uint8_t> buf;
  buf.reserve(kChunkBytes);
  for (std::size_t i = 0; i < n; ++i) {
    big ? putBE(buf, v.raw(i), width) : putLE(buf, v.raw(i), width);
    if (buf.size() + std::size_t(width) > kChunkBytes) {
      emit(buf.data(), buf.size());
      buf.clear();
    }
  }
  if (!buf.empty()) emit(buf.data(), buf.size());
}

// Text: one x row per line; floats in the shortest form that reads back to the same float.
void emitText(const Volume& v, const Df3Chunk& emit) {
  std::vector<std::uint8_t> buf;
  buf.reserve(kChunkBytes + 64);
  char num[64];
  const std::size_t n = v.sampleCount(), nx = std::size_t(v.nx());
  for (std::size_t i = 0; i < n; ++i) {
    std::to_chars_result r;
    if (v.type() == SampleType::Float32)
      r = std::to_chars(num, num + sizeof num, v.samplesFloat()[i]);
    else
      r = std::to_chars(num, num + sizeof num, v.raw(i));
    buf.insert(buf.end(), num, r.ptr);
    buf.push_back((i + 1) % nx == 0 ? '\n' : ' ');
    if (buf.size() >= kChunkBytes) {
      emit(buf.data(), buf.size());
      buf.clear();
    }
  }
  if (!buf.empty()) emit(buf.data(), buf.size());
}

}  // namespace

void encodeDf3Chunks(const Volume& v, const std::string& name, const Df3Chunk& emit) {
  if (v.sampleCount() == 0) fail(name, "cannot write an empty volume");
  const Df3Format& f = v.format();
  std::vector<std::uint8_t> head;
  if (f.kind == Df3Kind::Stock) {
    if (f.type == SampleType::Float32) fail(name, "a stock DF3 cannot hold Float samples");
    putBE(head, std::uint32_t(v.nx()), 2);
    putBE(head, std::uint32_t(v.ny()), 2);
    putBE(head, std::uint32_t(v.nz()), 2);
    emit(head.data(), head.size());
    emitSamples(v, sampleBytes(f.type), true, emit);
    return;
  }
  if (f.type == SampleType::UInt32) fail(name, "an extended DF3 cannot hold 32-bit integer samples");
  checkFloats(v, name);
  const bool text = f.encoding == Df3Encoding::Text;
  const std::string header = std::string("[Type] ") + sampleTypeName(f.type) + "\n" +
                             "[Format] " + (text ? "Text" : "Binary") + "\n" +
                             "[X_size] " + std::to_string(v.nx()) + "\n" +
                             "[Y_size] " + std::to_string(v.ny()) + "\n" +
                             "[Z_size] " + std::to_string(v.nz()) + "\n" +
                             "[Endian] " + (f.endian == Endian::Big ? "Big" : "Little") + "\n" +
                             "[Cyclic] " + (f.cyclic ? "On" : "Off") + "\n" + "[Data]\n";
  emit(reinterpret_cast<const std::uint8_t*>(header.data()), header.size());
  if (text) emitText(v, emit);
  else emitSamples(v, sampleBytes(f.type), f.endian == Endian::Big, emit);
}

std::vector<std::uint8_t> encodeDf3(const Volume& v, const std::string& name) {
  std::vector<std::uint8_t> out;
  encodeDf3Chunks(v, name, [&](const std::uint8_t* p, std::size_t n) { out.insert(out.end(), p, p + n); });
  return out;
}

void writeDf3File(const std::string& path, const Volume& volume) {
  try {
    AtomicFile file(path);  // unnamed until complete: a killed writer leaves nothing
    encodeDf3Chunks(volume, path, [&](const std::uint8_t* p, std::size_t n) { file.write(p, n); });
    file.commit();
  } catch (const Df3Error&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw Df3Error(e.what());  // already "PATH: problem"
  }
}

}  // namespace npr
