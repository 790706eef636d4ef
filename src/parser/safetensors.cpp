#include "safetensors.hpp"

#include <bit>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "../common/read_file.hpp"
#include "llmbt/error.hpp"

namespace llmbt::parser::safetensors {
namespace {

static_assert(std::endian::native == std::endian::little, "safetensors data is little-endian");

// A header larger than this is no model file (BERT-large's header is about 40 KB).
constexpr std::uint64_t kMaxHeaderBytes = 100'000'000;

float half_to_float(std::uint16_t h) {
  const std::uint32_t sign = (h & 0x8000u) << 16;
  std::uint32_t exponent = (h >> 10) & 0x1fu;
  std::uint32_t mantissa = h & 0x3ffu;
  std::uint32_t bits;
  if (exponent == 0x1f) {
    bits = sign | 0x7f800000u | (mantissa << 13);  // inf, nan
  } else if (exponent != 0) {
    bits = sign | ((exponent + 112) << 23) | (mantissa << 13);
  } else if (mantissa == 0) {
    bits = sign;
  } else {  // subnormal: normalise
    exponent = 113;
    while (!(mantissa & 0x400u)) {
      mantissa <<= 1;
      --exponent;
    }
    bits = sign | (exponent << 23) | ((mantissa & 0x3ffu) << 13);
  }
  return std::bit_cast<float>(bits);
}

std::size_t dtype_bytes(const std::string& dtype) {
  if (dtype == "F32") return 4;
  if (dtype == "F16" || dtype == "BF16") return 2;
  return 0;
}

}  // namespace

Tensors read_file(const std::string& path) {
  const std::string bytes = detail::read_text_file(path);
  auto fail = [&](const std::string& reason) { return InputError(path, 0, reason); };
  if (bytes.size() < 8) throw fail("not a safetensors file (shorter than its 8-byte header size)");
  std::uint64_t header_size = 0;
  std::memcpy(&header_size, bytes.data(), 8);
  if (header_size > kMaxHeaderBytes || header_size > bytes.size() - 8)
    throw fail("not a safetensors file (header size " + std::to_string(header_size) +
               " does not fit the file)");
  const nlohmann::json header =
      nlohmann::json::parse(bytes.begin() + 8, bytes.begin() + 8 + static_cast<long>(header_size),
                            nullptr, /*allow_exceptions=*/false);
  if (!header.is_object()) throw fail("the safetensors header is not a JSON object");
  const char* data = bytes.data() + 8 + header_size;
  const std::uint64_t data_size = bytes.size() - 8 - header_size;

  Tensors tensors;
  for (const auto& [name, entry] : header.items()) {
    if (name == "__metadata__") continue;
    const auto where = "tensor '" + name + "': ";
    if (!entry.is_object() || !entry.contains("dtype") || !entry.contains("shape") ||
        !entry.contains("data_offsets") || !entry["dtype"].is_string() ||
        !entry["shape"].is_array() || !entry["data_offsets"].is_array() ||
        entry["data_offsets"].size() != 2)
      throw fail(where + "needs dtype, shape and data_offsets [begin, end]");
    const std::string dtype = entry["dtype"];
    const std::size_t width = dtype_bytes(dtype);
    if (width == 0) throw fail(where + "dtype " + dtype + " is not F32, F16 or BF16");
    Tensor t;
    std::uint64_t count = 1;
    for (const auto& d : entry["shape"]) {
      if (!d.is_number_unsigned() || d.get<std::uint64_t>() > (1ull << 32))
        throw fail(where + "a dimension is not a size");
      t.shape.push_back(d.get<std::int64_t>());
      count *= d.get<std::uint64_t>();
    }
    const auto& offsets = entry["data_offsets"];
    if (!offsets[0].is_number_unsigned() || !offsets[1].is_number_unsigned())
      throw fail(where + "data_offsets are not sizes");
    const std::uint64_t begin = offsets[0], end = offsets[1];
    if (begin > end || end > data_size || end - begin != count * width)
      throw fail(where + "data_offsets [" + std::to_string(begin) + ", " + std::to_string(end) +
                 "] do not fit its shape or the file");
    t.data.resize(count);
    const char* p = data + begin;
    for (std::uint64_t i = 0; i < count; ++i) {
      if (width == 4) {
        std::memcpy(&t.data[i], p + 4 * i, 4);
      } else {
        std::uint16_t h;
        std::memcpy(&h, p + 2 * i, 2);
        t.data[i] = dtype == "F16" ? half_to_float(h)
                                   : std::bit_cast<float>(static_cast<std::uint32_t>(h) << 16);
      }
    }
    tensors.emplace(name, std::move(t));
  }
  return tensors;
}

void write_file(const std::string& path, const Tensors& tensors) {
  nlohmann::json header = nlohmann::json::object();
  std::uint64_t offset = 0;
  for (const auto& [name, t] : tensors) {
    const std::uint64_t size = 4 * t.data.size();
    header[name] = {
        {"dtype", "F32"}, {"shape", t.shape}, {"data_offsets", {offset, offset + size}}};
    offset += size;
  }
  std::string text = header.dump();
  text.append((8 - text.size() % 8) % 8, ' ');  // the data starts 8-byte aligned
  std::ofstream out(path, std::ios::binary);
  const std::uint64_t header_size = text.size();
  out.write(reinterpret_cast<const char*>(&header_size), 8);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  for (const auto& [name, t] : tensors)
    out.write(reinterpret_cast<const char*>(t.data.data()),
              static_cast<std::streamsize>(4 * t.data.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace llmbt::parser::safetensors
