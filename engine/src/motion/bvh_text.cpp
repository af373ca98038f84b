// The reader's lexical pieces that run once per token of the hierarchy (bvh_text.hpp).
#include "bvh_text.hpp"

#include <fast_float/fast_float.h>

#include <system_error>

namespace keyscope::motion::detail {

std::string quote_token(std::string_view token) {
  constexpr std::size_t kMaxShown = 40;
  std::string text = "\"";
  for (std::size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const auto byte = static_cast<unsigned char>(token[i]);
    if (byte < 0x20 || byte == 0x7f) {
      static constexpr char kHex[] = "0123456789abcdef";
      text += "\\x";
      text += kHex[byte >> 4];
      text += kHex[byte & 0xf];
    } else {
      text += token[i];
    }
  }
  if (token.size() > kMaxShown) text += "...";
  text += '"';
  return text;
}

std::string found(std::string_view token) {
  return token.empty() ? std::string("end of file") : quote_token(token);
}

std::optional<ChannelType> channel_from_name(std::string_view name) {
  static constexpr ChannelType kAll[] = {ChannelType::Xposition, ChannelType::Yposition,
                                         ChannelType::Zposition, ChannelType::Xrotation,
                                         ChannelType::Yrotation, ChannelType::Zrotation};
  for (ChannelType type : kAll)
    if (equals_ignoring_case(name, channel_type_name(type))) return type;
  return std::nullopt;
}

const char* parse_number(const char* first, const char* last, double& value) {
  const auto parsed = fast_float::from_chars(first, last, value);
  return parsed.ec == std::errc() ? parsed.ptr : nullptr;
}

std::optional<double> whole_token_number(std::string_view token) {
  double value = 0;
  if (token.size() >= 2 && token[0] == '+' && token[1] != '-' && token[1] != '+') token.remove_prefix(1);
  const char* first = token.data();
  const char* last = token.data() + token.size();
  const auto result = fast_float::from_chars(first, last, value);
  if (result.ec != std::errc() || result.ptr != last || token.empty()) return std::nullopt;
  return value;
}

}  // namespace keyscope::motion::detail
