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

// The first sample of f[first, end) that is NaN or infinite (all exponent bits set), or end.
// Each run of samples is first tested as a whole, branch-free (the compiler vectorises the
// test), so that a finite volume, the usual case, costs one pass at memory speed.
std::size_t firstNonFinite(const float* f, std::size_t first, std::size_t end) {
  constexpr std::uint32_t kExponent = 0x7f800000u;
  constexpr std::size_t kRun = 4096;
  for (std::size_t run = first; run < end; run += kRun) {
    const std::size_t stop = std::min(end, run + kRun);
    std::uint32_t any = 0;
    for (std::size_t n = run; n < stop; ++n) {
      std::uint32_t bits;
      std::memcpy(&bits, f + n, sizeof bits);
      any |= std::uint32_t((bits & kExponent) == kExponent);
    }
    if (any)
      for (std::size_t n = run; n < stop; ++n)
        if (!std::isfinite(f[n])) return n;
  }
  return end;
}

// Samples [first, end) of a Float32 volume must be finite: a reader refuses NaN and infinities.
void checkFloats(const Volume& v, std::size_t first, std::size_t end, const std::string& name) {
  if (v.type() != SampleType::Float32) return;
  const auto& f = v.samplesFloat();
  const std::size_t n = firstNonFinite(f.data(), first, end);
  if (n == end) return;
  const std::size_t nx = std::size_t(v.nx()), ny = std::size_t(v.ny());
  fail(name, std::string("cannot write a ") + (std::isnan(f[n]) ? "NaN" : "infinite") + " Float sample (at x=" +
                 std::to_string(n % nx) + " y=" + std::to_string((n / nx) % ny) + " z=" +
                 std::to_string(n / (nx * ny)) + ")");
}

// What follows sample i in a text DF3: a space, or a line break after each x row.
char textSeparatorAfter(std::size_t i, std::size_t nx) { return (i + 1) % nx == 0 ? '\n' : ' '; }

// The file's bytes go out in pieces of at most this many bytes (no second copy of the volume).
constexpr std::size_t kChunkBytes = std::size_t(4) << 20;

// Checks that the format can hold the volume; the header's bytes.
std::vector<std::uint8_t> header(const Volume& v, const std::string& name) {
  if (v.sampleCount() == 0) fail(name, "cannot write an empty volume");
  const Df3Format& f = v.format();
  std::vector<std::uint8_t> head;
  if (f.kind == Df3Kind::Stock) {
    if (f.type == SampleType::Float32) fail(name, "a stock DF3 cannot hold Float samples");
    putBE(head, std::uint32_t(v.nx()), 2);
    putBE(head, std::uint32_t(v.ny()), 2);
    putBE(head, std::uint32_t(v.nz()), 2);
    return head;
  }
  if (f.type == SampleType::UInt32) fail(name, "an extended DF3 cannot hold 32-bit integer samples");
  const bool text = f.encoding == Df3Encoding::Text;
  const std::string h = std::string("[Type] ") + sampleTypeName(f.type) + "\n" +
                        "[Format] " + (text ? "Text" : "Binary") + "\n" +
                        "[X_size] " + std::to_string(v.nx()) + "\n" +
                        "[Y_size] " + std::to_string(v.ny()) + "\n" +
                        "[Z_size] " + std::to_string(v.nz()) + "\n" +
                        "[Endian] " + (f.endian == Endian::Big ? "Big" : "Little") + "\n" +
                        "[Cyclic] " + (f.cyclic ? "On" : "Off") + "\n" + "[Data]\n";
  return std::vector<std::uint8_t>(h.begin(), h.end());
}

// Samples [first, end) as the file stores them, emitted in pieces: straight from the volume's
// memory where that already is the file's encoding, else through a buffer. Text: one x row per
// line; floats in the shortest form that reads back to the same float.
void emitSamples(const Volume& v, std::size_t first, std::size_t end, const Df3Chunk& emit) {
  const Df3Format& f = v.format();
  const int width = sampleBytes(f.type);
  const bool text = f.kind == Df3Kind::Extended && f.encoding == Df3Encoding::Text;
  const bool big = f.kind == Df3Kind::Stock || f.endian == Endian::Big;
  constexpr bool kHostLittle = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;
  if (!text && (width == 1 || big != kHostLittle)) {
    const void* memory = v.type() == SampleType::UInt8    ? static_cast<const void*>(v.samples8().data())
                         : v.type() == SampleType::UInt16 ? static_cast<const void*>(v.samples16().data())
                         : v.type() == SampleType::UInt32 ? static_cast<const void*>(v.samples32().data())
                                                          : static_cast<const void*>(v.samplesFloat().data());
    const std::uint8_t* bytes = static_cast<const std::uint8_t*>(memory) + first * std::size_t(width);
    const std::size_t total = (end - first) * std::size_t(width);
    for (std::size_t at = 0; at < total; at += kChunkBytes) emit(bytes + at, std::min(kChunkBytes, total - at));
    return;
  }
  std::vector<std::uint8_t> buf;
  buf.reserve(kChunkBytes + 64);
  char num[64];
  const std::size_t nx = std::size_t(v.nx());
  for (std::size_t i = first; i < end; ++i) {
    if (!text) {
      big ? putBE(buf, v.raw(i), width) : putLE(buf, v.raw(i), width);
    } else {
      const std::to_chars_result r = v.type() == SampleType::Float32
                                         ? std::to_chars(num, num + sizeof num, v.samplesFloat()[i])
                                         : std::to_chars(num, num + sizeof num, v.raw(i));
      buf.insert(buf.end(), num, r.ptr);
      buf.push_back(textSeparatorAfter(i, nx));
    }
    if (buf.size() >= kChunkBytes) {
      emit(buf.data(), buf.size());
      buf.clear();
    }
  }
  if (!buf.empty()) emit(buf.data(), buf.size());
}

}  // namespace

void encodeDf3Chunks(const Volume& v, const std::string& name, const Df3Chunk& emit) {
  const std::vector<std::uint8_t> head = header(v, name);
  checkFloats(v, 0, v.sampleCount(), name);
  emit(head.data(), head.size());
  emitSamples(v, 0, v.sampleCount(), emit);
}

std::vector<std::uint8_t> encodeDf3(const Volume& v, const std::string& name) {
  std::vector<std::uint8_t> out;
  encodeDf3Chunks(v, name, [&](const std::uint8_t* p, std::size_t n) { out.insert(out.end(), p, p + n); });
  return out;
}

// ---- Df3Writer ----

struct Df3Writer::Impl {
  std::string path;
  const Volume& volume;
  AtomicFile file;
  std::size_t written = 0;
  Impl(const std::string& p, const Volume& v) : path(p), volume(v), file(p) {}
};

Df3Writer::Df3Writer(const std::string& path, const Volume& volume) {
  const std::vector<std::uint8_t> head = header(volume, path);  // refuses before creating anything
  try {
    impl_ = std::make_unique<Impl>(path, volume);
    impl_->file.write(head.data(), head.size());
  } catch (const std::runtime_error& e) {
    throw Df3Error(e.what());  // already "PATH: problem"
  }
}

Df3Writer::~Df3Writer() = default;

void Df3Writer::writeSamples(std::size_t end) {
  Impl& w = *impl_;
  end = std::min(end, w.volume.sampleCount());
  if (end <= w.written) return;
  checkFloats(w.volume, w.written, end, w.path);
  try {
    emitSamples(w.volume, w.written, end, [&](const std::uint8_t* p, std::size_t n) { w.file.write(p, n); });
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const Df3Error*>(&e)) throw;
    throw Df3Error(e.what());
  }
  w.written = end;
}

void Df3Writer::skipZeros(std::size_t end) {
  Impl& w = *impl_;
  end = std::min(end, w.volume.sampleCount());
  if (end <= w.written) return;
  const Df3Format& f = w.volume.format();
  try {
    if (f.kind == Df3Kind::Extended && f.encoding == Df3Encoding::Text) {
      // "0" for each sample (as emitSamples writes a zero of any type), one x row per line.
      const std::size_t nx = std::size_t(w.volume.nx());
      std::string text;
      for (std::size_t i = w.written; i < end; ++i) {
        text += '0';
        text += textSeparatorAfter(i, nx);
        if (text.size() >= kChunkBytes) {
          w.file.write(text.data(), text.size());
          text.clear();
        }
      }
      w.file.write(text.data(), text.size());
    } else {
      w.file.writeZeros((end - w.written) * std::size_t(sampleBytes(f.type)));
    }
  } catch (const std::runtime_error& e) {
    throw Df3Error(e.what());
  }
  w.written = end;
}

void Df3Writer::commit() {
  writeSamples(impl_->volume.sampleCount());
  try {
    impl_->file.commit();
  } catch (const std::runtime_error& e) {
    throw Df3Error(e.what());
  }
}

void writeDf3File(const std::string& path, const Volume& volume) {
  Df3Writer writer(path, volume);
  writer.commit();
}

}  // namespace npr
