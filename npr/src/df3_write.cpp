// Writers of stock and extended DF3 files; files appear only when complete (npr/atomic_file.h).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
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

void putText(std::vector<std::uint8_t>& out, const std::string& s) {
  out.insert(out.end(), s.begin(), s.end());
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

}  // namespace

std::vector<std::uint8_t> encodeDf3(const Volume& v, const std::string& name) {
  if (v.sampleCount() == 0) fail(name, "cannot write an empty volume");
  const Df3Format& f = v.format();
  const std::size_t n = v.sampleCount();
  std::vector<std::uint8_t> out;
  if (f.kind == Df3Kind::Stock) {
    if (f.type == SampleType::Float32) fail(name, "a stock DF3 cannot hold Float samples");
    const int w = sampleBytes(f.type);
    out.reserve(6 + n * std::size_t(w));
    putBE(out, std::uint32_t(v.nx()), 2);
    putBE(out, std::uint32_t(v.ny()), 2);
    putBE(out, std::uint32_t(v.nz()), 2);
    for (std::size_t i = 0; i < n; ++i) putBE(out, v.raw(i), w);
    return out;
  }
  if (f.type == SampleType::UInt32) fail(name, "an extended DF3 cannot hold 32-bit integer samples");
  checkFloats(v, name);
  const bool text = f.encoding == Df3Encoding::Text;
  std::string header = std::string("[Type] ") + sampleTypeName(f.type) + "\n" +
                       "[Format] " + (text ? "Text" : "Binary") + "\n" +
                       "[X_size] " + std::to_string(v.nx()) + "\n" +
                       "[Y_size] " + std::to_string(v.ny()) + "\n" +
                       "[Z_size] " + std::to_string(v.nz()) + "\n" +
                       "[Endian] " + (f.endian == Endian::Big ? "Big" : "Little") + "\n" +
                       "[Cyclic] " + (f.cyclic ? "On" : "Off") + "\n" + "[Data]\n";
  putText(out, header);
  if (!text) {
    const int w = sampleBytes(f.type);
    out.reserve(out.size() + n * std::size_t(w));
    for (std::size_t i = 0; i < n; ++i)
      f.endian == Endian::Big ? putBE(out, v.raw(i), w) : putLE(out, v.raw(i), w);
    return out;
  }
  // Text: one x row per line; floats in the shortest form that reads back to the same float.
  char buf[64];
  const std::size_t nx = std::size_t(v.nx());
  for (std::size_t i = 0; i < n; ++i) {
    std::to_chars_result r;
    if (f.type == SampleType::Float32)
      r = std::to_chars(buf, buf + sizeof buf, v.samplesFloat()[i]);
    else
      r = std::to_chars(buf, buf + sizeof buf, v.raw(i));
    out.insert(out.end(), buf, r.ptr);
    out.push_back((i + 1) % nx == 0 ? '\n' : ' ');
  }
  return out;
}

void writeDf3File(const std::string& path, const Volume& volume) {
  const std::vector<std::uint8_t> data = encodeDf3(volume, path);
  try {
    AtomicFile file(path);  // unnamed until complete: a killed writer leaves nothing
    file.write(data.data(), data.size());
    file.commit();
  } catch (const std::runtime_error& e) {
    throw Df3Error(e.what());  // already "PATH: problem"
  }
}

}  // namespace npr
