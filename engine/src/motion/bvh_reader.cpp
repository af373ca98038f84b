// The BVH reader: the hierarchy and the motion rows, every error with its line and column. The
// lexical pieces it is made of (byte classes, keywords, numbers) are in bvh_text.hpp.
#include "keyscope/motion/bvh_reader.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <new>
#include <set>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "bvh_reader_detail.hpp"
#include "bvh_text.hpp"

namespace keyscope::motion {
namespace {

// Thrown inside the reader once the error is recorded; never leaves read_bvh.
struct StopReading {};

using detail::channel_from_name;
using detail::equals_ignoring_case;
using detail::found;
using detail::is_blank;
using detail::is_control;
using detail::is_line_end;
using detail::is_space;
using detail::parse_number;
using detail::parse_plain_decimal;
using detail::quote_token;
using detail::starts_with_ignoring_case;
using detail::whole_token_number;

struct Token {
  std::string_view text;  // empty at end of input
  int line = 0;
  int column = 0;
};

struct OpenJoint {
  int index = 0;
  bool has_offset = false;
  bool has_channels = false;
  bool has_child = false;
};

#if KEYSCOPE_BVH_WIDE_ROWS
// The row at the cursor when it has the usual shape: exactly `channels` plain decimals (an
// optional '-', digits, at most one '.', 1 to 15 digits, at most 16 bytes), blanks between
// them, a line end after them, and at least 64 bytes of input from every block. Masks of 64
// bytes at a time (SSE2) give the tokens' starts and ends, so no branch waits on a number's
// length and finding the next value does not wait for the previous one. Returns the row's line
// end, where read_row leaves the cursor; nullptr for anything else (`out` partly written):
// read_row then reads the row again and gives today's values or error.
const char* read_wide_row(const char* row, const char* text_begin, const char* end, double* out, int channels) {
  // The value loads reach 17 bytes before a token's end: keep them after the start of the input.
  if (row - text_begin < 16) return nullptr;
  const char* block = row;
  std::uint64_t space_before = 1;  // the row starts at a token: the byte before it is space
  int column = 0;
  // Tokens that start in the first 48 bytes of a block end inside it (at most 16 bytes).
  constexpr unsigned kStride = 48;
  constexpr std::uint64_t kLastBit = std::uint64_t{1} << 63;
  // The index of the lowest set bit of a mask that has one (kLastBit where none may be).
  const auto first_bit = [](std::uint64_t mask) { return static_cast<unsigned>(std::countr_zero(mask)); };
  while (end - block >= 64) {
    std::uint64_t spaces = 0, line_ends = 0, numeric = 0, points = 0, minuses = 0;
    for (unsigned part = 0; part < 4; ++part) {
      const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(block + 16 * part));
      const __m128i line_end = _mm_or_si128(_mm_cmpeq_epi8(bytes, _mm_set1_epi8('\n')), _mm_cmpeq_epi8(bytes, _mm_set1_epi8('\r')));
      const __m128i blank = _mm_or_si128(_mm_cmpeq_epi8(bytes, _mm_set1_epi8(' ')), _mm_cmpeq_epi8(bytes, _mm_set1_epi8('\t')));
      // '0'..'9', '-' and '.' ('/' sits between them and is taken out): (byte - '-') < 13 unsigned.
      const __m128i from_minus = _mm_add_epi8(bytes, _mm_set1_epi8(static_cast<char>(0x80 - '-')));
      const __m128i in_range = _mm_cmplt_epi8(from_minus, _mm_set1_epi8(static_cast<char>(-128 + 13)));
      const __m128i number_byte = _mm_andnot_si128(_mm_cmpeq_epi8(bytes, _mm_set1_epi8('/')), in_range);
      const auto shift = 16 * part;
      const auto bits = [&](__m128i mask) { return static_cast<std::uint64_t>(static_cast<unsigned>(_mm_movemask_epi8(mask))) << shift; };
      spaces |= bits(_mm_or_si128(line_end, blank));
      line_ends |= bits(line_end);
      numeric |= bits(number_byte);
      points |= bits(_mm_cmpeq_epi8(bytes, _mm_set1_epi8('.')));
      minuses |= bits(_mm_cmpeq_epi8(bytes, _mm_set1_epi8('-')));
    }
    const std::uint64_t after_space = (spaces << 1) | space_before;
    const std::uint64_t all_starts = ~spaces & after_space;
    const auto line_end_at = static_cast<unsigned>(std::countr_zero(line_ends));  // 64: none here
    const std::uint64_t in_row = line_end_at == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << line_end_at) - 1;
    // Any byte of the row that is no number's, or a '-' inside a token: not this shape.
    if (((~(spaces | numeric) | (minuses & ~all_starts)) & in_row) != 0) return nullptr;
    std::uint64_t starts = all_starts & in_row & ((std::uint64_t{1} << kStride) - 1);
    // The ends of this block's tokens: the first space after each, skipping the ends of
    // tokens that started in the block before.
    std::uint64_t ends = spaces & ~after_space & ~((starts & (0 - starts)) - 1);
    for (; starts != 0; starts &= starts - 1, ends &= ends - 1) {
      const unsigned start = first_bit(starts);
      // No end in the block reads as 64: a length past 16 (start < 48), refused below.
      const unsigned length = static_cast<unsigned>(std::countr_zero(ends)) - start;
      const std::uint64_t points_on = (points >> start) | kLastBit;
      const unsigned point_at = first_bit(points_on);
      const unsigned second_point_at = first_bit((points_on & (points_on - 1)) | kLastBit);
      const unsigned negative = static_cast<unsigned>(minuses >> start) & 1;
      const unsigned has_point = point_at < length ? 1 : 0;
      const unsigned digit_count = length - negative - has_point;
      if (column == channels || length > 16 || second_point_at < length || digit_count - 1 >= 15) return nullptr;
      const unsigned fraction_digits = has_point != 0 ? length - 1 - point_at : 0;
      out[column++] = detail::value_of_checked_decimal(block + start + length, negative != 0, has_point != 0, digit_count, fraction_digits);
    }
    if (line_end_at <= kStride) {
      if (column != channels) return nullptr;
      return block + line_end_at;
    }
    space_before = (spaces >> (kStride - 1)) & 1;
    block += kStride;
  }
  return nullptr;
}
#else
const char* read_wide_row(const char*, const char*, const char*, double*, int) { return nullptr; }
#endif

// read_row's arithmetic without its messages, for the rows a helper thread reads: the row at
// `row` (its first byte not blank) with exactly `channels` values, each parse_plain_decimal or
// fast_float reads to a finite double ended by a blank or a line end, then only blanks up to a
// line end or `end`. Returns where read_row would leave the cursor, nullptr for anything read_row
// would stop at (the caller then lets read_row find it, with its message).
const char* read_plain_row(const char* row, const char* end, double* out, int channels) {
  const char* cursor = row;
  for (int column = 0; column < channels; ++column) {
    while (cursor != end && is_blank(*cursor)) ++cursor;
    if (cursor == end || is_line_end(*cursor)) return nullptr;
    if (*cursor == '+' && cursor + 1 != end && cursor[1] != '-' && cursor[1] != '+') ++cursor;
    const char* number_end = parse_plain_decimal(cursor, end, out[column]);
    if (number_end == nullptr) {
      number_end = parse_number(cursor, end, out[column]);
      if (number_end == nullptr || !std::isfinite(out[column])) return nullptr;
    }
    if (number_end != end && !is_space(*number_end)) return nullptr;
    cursor = number_end;
  }
  while (cursor != end && is_blank(*cursor)) ++cursor;
  return cursor == end || is_line_end(*cursor) ? cursor : nullptr;
}

// The rows of [first, last) as one helper thread reads them: every non-blank line one row.
struct RowsChunk {
  std::vector<double> values;
  std::int64_t rows = 0;
  bool usual = false;  // false: something read_row has to look at (an error, a limit, odd text)
};

// Reads the rows of [first, last); `last` is just after a line end or the end of the input, so
// no row is cut. `end` (the input's end) bounds the wide loads. At most `max_rows` rows.
void read_rows_chunk(const char* first, const char* last, const char* text_begin, const char* end, int channels,
                     std::int64_t max_rows, RowsChunk& chunk) {
  try {
    // As read_rows reserves: no more rows than the bytes could hold, so a lying header cannot
    // allocate; without it the vector's growth would copy the half about twice over.
    const std::int64_t rows_that_fit = static_cast<std::int64_t>(last - first) / (2 * channels) + 1;
    chunk.values.reserve(static_cast<std::size_t>(std::min(max_rows, rows_that_fit)) * static_cast<std::size_t>(channels));
    const char* cursor = first;
    while (true) {
      while (cursor != last && is_space(*cursor)) ++cursor;
      if (cursor == last) break;
      if (chunk.rows == max_rows) return;
      const std::size_t row_start = chunk.values.size();
      chunk.values.resize(row_start + static_cast<std::size_t>(channels));
      double* out = chunk.values.data() + row_start;
      const char* row_end = read_wide_row(cursor, text_begin, end, out, channels);
      if (row_end == nullptr) row_end = read_plain_row(cursor, last, out, channels);
      if (row_end == nullptr) return;
      cursor = row_end;
      ++chunk.rows;
    }
    chunk.usual = true;
  } catch (const std::bad_alloc&) {
    // Left to the sequential reading, which meets the same shortage where it always did.
  }
}

class Reader {
 public:
  Reader(std::string_view text, std::string_view source_name, const BvhLimits& limits, const detail::RowReading& options)
      : text_(text), limits_(limits), options_(options), wide_rows_(options.wide_rows), cursor_(text.data()), end_(text.data() + text.size()),
        line_start_(text.data()) {
    result_.clip.emplace();
    clip().source_name = std::string(source_name);
  }

  BvhReadResult run() {
    try {
      read_all();
    } catch (const StopReading&) {
      result_.clip.reset();
    }
    return std::move(result_);
  }

 private:
  Clip& clip() { return *result_.clip; }

  // ---- errors and warnings ----------------------------------------------------------------

  [[noreturn]] void fail(BvhErrorCode code, int line, int column, std::string message,
                         int frame = -1, std::string channel = {}) {
    BvhError error;
    error.file = clip().source_name;
    error.line = line;
    error.column = column;
    error.frame = frame;
    error.channel = std::move(channel);
    error.message = std::move(message);
    error.code = code;
    result_.error = std::move(error);
    throw StopReading{};
  }
  [[noreturn]] void fail_at(BvhErrorCode code, const Token& token, std::string message) {
    fail(code, token.line, token.column, std::move(message));
  }
  void warn(BvhWarningCode code, int line, int column, std::string message) {
    BvhWarning warning;
    warning.file = clip().source_name;
    warning.line = line;
    warning.column = column;
    warning.message = std::move(message);
    warning.code = code;
    result_.warnings.push_back(std::move(warning));
  }

  int column_of(const char* position) const { return static_cast<int>(position - line_start_) + 1; }

  // ---- scanning ---------------------------------------------------------------------------

  // Consumes one line ending at the cursor: LF, CR LF or a lone CR.
  void consume_line_end() {
    if (*cursor_ == '\r') {
      ++cursor_;
      if (cursor_ != end_ && *cursor_ == '\n') ++cursor_;
    } else {
      ++cursor_;
    }
    ++line_;
    line_start_ = cursor_;
  }

  void skip_space() {
    while (cursor_ != end_) {
      if (is_blank(*cursor_)) {
        ++cursor_;
      } else if (is_line_end(*cursor_)) {
        consume_line_end();
      } else {
        break;
      }
    }
  }

  void skip_blanks() {
    while (cursor_ != end_ && is_blank(*cursor_)) ++cursor_;
  }

  void reject_control_bytes(std::string_view text, const char* where) {
    for (std::size_t i = 0; i < text.size(); ++i)
      if (is_control(text[i]))
        fail(BvhErrorCode::InvalidByte, line_, column_of(where + i),
             "expected text, found the control byte " + quote_token(text.substr(i, 1)));
  }

  // The next whitespace-separated word, across lines.
  Token next_token() {
    skip_space();
    Token token{{}, line_, column_of(cursor_)};
    const char* start = cursor_;
    while (cursor_ != end_ && !is_space(*cursor_)) ++cursor_;
    token.text = std::string_view(start, static_cast<std::size_t>(cursor_ - start));
    reject_control_bytes(token.text, start);
    return token;
  }

  Token peek_token() {
    const char* saved_cursor = cursor_;
    const char* saved_line_start = line_start_;
    const int saved_line = line_;
    Token token = next_token();
    cursor_ = saved_cursor;
    line_start_ = saved_line_start;
    line_ = saved_line;
    return token;
  }

  // The rest of the current line, without surrounding blanks (names may contain spaces).
  Token rest_of_line() {
    skip_blanks();
    Token token{{}, line_, column_of(cursor_)};
    const char* start = cursor_;
    while (cursor_ != end_ && !is_line_end(*cursor_)) ++cursor_;
    const char* stop = cursor_;
    while (stop != start && is_blank(stop[-1])) --stop;
    token.text = std::string_view(start, static_cast<std::size_t>(stop - start));
    reject_control_bytes(token.text, start);
    return token;
  }

  double number_token(const char* what) {
    const Token token = next_token();
    const std::optional<double> value = whole_token_number(token.text);
    if (!value) fail_at(BvhErrorCode::ExpectedNumber, token, std::string("expected a number (") + what + "), found " + found(token.text));
    if (!std::isfinite(*value))
      fail_at(BvhErrorCode::NonFiniteNumber, token, std::string("expected a finite number (") + what + "), found " + found(token.text));
    return *value;
  }

  // ---- hierarchy --------------------------------------------------------------------------

  void read_all() {
    if (text_.size() > limits_.max_input_bytes)
      fail(BvhErrorCode::InputTooLarge, 0, 0,
           "input of " + std::to_string(text_.size()) + " bytes is larger than the limit of " +
               std::to_string(limits_.max_input_bytes));
    const auto starts_with_bytes = [&](std::string_view bom) { return text_.substr(0, bom.size()) == bom; };
    if (starts_with_bytes("\xEF\xBB\xBF") || starts_with_bytes("\xFE\xFF") || starts_with_bytes("\xFF\xFE"))
      fail(BvhErrorCode::ByteOrderMark, 1, 1, "expected HIERARCHY, found a byte-order mark (save the file as plain ASCII/UTF-8 without BOM)");

    Token first = next_token();
    if (first.text.empty()) fail_at(BvhErrorCode::EmptyInput, first, "expected HIERARCHY, found an empty file");
    if (!equals_ignoring_case(first.text, "HIERARCHY"))
      fail_at(BvhErrorCode::MissingHierarchy, first, "expected HIERARCHY, found " + found(first.text));

    Token root = next_token();
    if (!equals_ignoring_case(root.text, "ROOT"))
      fail_at(BvhErrorCode::MissingRoot, root, "expected ROOT, found " + found(root.text));
    int root_count = 0;
    while (true) {
      ++root_count;
      if (root_count == 2)
        warn(BvhWarningCode::MultipleRoots, root.line, root.column,
             "more than one ROOT; every ROOT is read as a root of the clip");
      read_joint_tree(root);
      Token next = next_token();
      if (equals_ignoring_case(next.text, "ROOT")) {
        root = next;
        continue;
      }
      if (equals_ignoring_case(next.text, "MOTION")) break;
      if (next.text == "}") fail_at(BvhErrorCode::UnmatchedCloseBrace, next, "expected ROOT or MOTION, found a '}' with no open joint");
      if (next.text.empty()) fail_at(BvhErrorCode::MissingMotion, next, "expected MOTION, found end of file");
      fail_at(BvhErrorCode::UnexpectedToken, next, "expected ROOT or MOTION, found " + found(next.text));
    }
    read_motion();
  }

  // Reads the name (if any) and the '{' after ROOT/JOINT/End Site, and opens the joint.
  void open_joint(const Token& keyword, bool is_end_site, std::vector<OpenJoint>& open) {
    Token name = rest_of_line();
    bool brace_on_name_line = false;
    if (name.text == "{") {
      name.text = {};
      brace_on_name_line = true;
    } else if (name.text.size() >= 2 && name.text.back() == '{' && is_blank(name.text[name.text.size() - 2])) {
      name.text.remove_suffix(1);
      while (!name.text.empty() && is_blank(name.text.back())) name.text.remove_suffix(1);
      brace_on_name_line = true;
    }
    const std::string keyword_text = is_end_site ? "End Site" : std::string(keyword.text);
    if (!is_end_site && name.text.empty())
      fail_at(BvhErrorCode::MissingName, keyword, "expected a name after " + keyword_text + ", found end of line");
    if (name.text.size() > limits_.max_name_length)
      fail_at(BvhErrorCode::NameTooLong, name,
              "name of " + std::to_string(name.text.size()) + " bytes is longer than the limit of " +
                  std::to_string(limits_.max_name_length));
    if (!brace_on_name_line) {
      const Token brace = next_token();
      if (brace.text != "{")
        fail_at(BvhErrorCode::MissingOpenBrace, brace, "expected '{' after " + keyword_text + ", found " + found(brace.text));
    }
    if (static_cast<int>(open.size()) >= limits_.max_depth)
      fail_at(BvhErrorCode::NestingTooDeep, keyword,
              "joints nested deeper than the limit of " + std::to_string(limits_.max_depth));
    if (static_cast<int>(clip().joints.size()) >= limits_.max_joints)
      fail_at(BvhErrorCode::TooManyJoints, keyword,
              "more joints and end sites than the limit of " + std::to_string(limits_.max_joints));

    Joint joint;
    joint.name = std::string(name.text);
    joint.parent = open.empty() ? -1 : open.back().index;
    joint.is_end_site = is_end_site;
    joint.first_column = clip().channel_count;
    joint.source_line = keyword.line;
    if (!is_end_site && !joint_names_.insert(joint.name).second)
      warn(BvhWarningCode::DuplicateJointName, name.line, name.column,
           "joint name " + quote_token(joint.name) + " is used more than once");
    if (!open.empty()) open.back().has_child = true;
    open.push_back({static_cast<int>(clip().joints.size()), false, false, false});
    clip().joints.push_back(std::move(joint));
  }

  // ROOT ... up to its matching '}'. Iterative, so depth costs no stack.
  void read_joint_tree(const Token& root_keyword) {
    std::vector<OpenJoint> open;
    open_joint(root_keyword, false, open);
    while (!open.empty()) {
      OpenJoint& current = open.back();
      Joint& joint = clip().joints[current.index];
      const std::string joint_label = joint.is_end_site ? "End Site" : "joint " + quote_token(joint.name);
      const Token token = next_token();
      if (token.text.empty())
        fail_at(BvhErrorCode::UnclosedBrace, token,
                "expected '}' closing " + joint_label + " (line " + std::to_string(joint.source_line) + "), found end of file");
      if (token.text == "}") {
        if (!current.has_offset)
          fail_at(BvhErrorCode::MissingOffset, token, "expected OFFSET in " + joint_label + " before its '}'");
        open.pop_back();
      } else if (equals_ignoring_case(token.text, "OFFSET")) {
        if (current.has_offset) fail_at(BvhErrorCode::DuplicateOffset, token, "a second OFFSET in " + joint_label);
        if (current.has_child) fail_at(BvhErrorCode::DefinitionAfterChild, token, "OFFSET of " + joint_label + " after its first child");
        for (int axis = 0; axis < 3; ++axis) joint.offset[axis] = number_token("OFFSET x, y, z");
        current.has_offset = true;
      } else if (equals_ignoring_case(token.text, "CHANNELS")) {
        if (joint.is_end_site) fail_at(BvhErrorCode::InvalidEndSite, token, "expected OFFSET or '}' in End Site, found CHANNELS (an End Site has no channels)");
        if (current.has_channels) fail_at(BvhErrorCode::DuplicateChannels, token, "a second CHANNELS in " + joint_label);
        if (current.has_child) fail_at(BvhErrorCode::DefinitionAfterChild, token, "CHANNELS of " + joint_label + " after its first child");
        read_channels(joint);
        current.has_channels = true;
      } else if (equals_ignoring_case(token.text, "JOINT")) {
        if (joint.is_end_site) fail_at(BvhErrorCode::InvalidEndSite, token, "expected OFFSET or '}' in End Site, found JOINT (an End Site has no children)");
        open_joint(token, false, open);
      } else if (equals_ignoring_case(token.text, "End")) {
        if (joint.is_end_site) fail_at(BvhErrorCode::InvalidEndSite, token, "expected OFFSET or '}' in End Site, found End Site (an End Site has no children)");
        const Token site = next_token();
        if (!equals_ignoring_case(site.text, "Site"))
          fail_at(BvhErrorCode::UnexpectedToken, site, "expected Site after End, found " + found(site.text));
        open_joint(token, true, open);
      } else if (equals_ignoring_case(token.text, "MOTION")) {
        fail_at(BvhErrorCode::UnclosedBrace, token,
                "expected '}' closing " + joint_label + " (line " + std::to_string(joint.source_line) + "), found MOTION");
      } else if (channel_from_name(token.text)) {
        fail_at(BvhErrorCode::ChannelCountMismatch, token,
                "expected OFFSET, CHANNELS, JOINT, End Site or '}', found the channel name " + quote_token(token.text) +
                    " (more channel names than the CHANNELS count?)");
      } else {
        fail_at(BvhErrorCode::UnexpectedToken, token,
                "expected OFFSET, CHANNELS, JOINT, End Site or '}' in " + joint_label + ", found " + found(token.text));
      }
    }
  }

  void read_channels(Joint& joint) {
    const Token count_token = next_token();
    int count = -1;
    const char* last = count_token.text.data() + count_token.text.size();
    const auto parsed = std::from_chars(count_token.text.data(), last, count);
    if (count_token.text.empty() || parsed.ec != std::errc() || parsed.ptr != last || count < 0 ||
        count > kMaxChannelsPerJoint)
      fail_at(BvhErrorCode::InvalidChannelCount, count_token,
              "expected a channel count from 0 to " + std::to_string(kMaxChannelsPerJoint) + ", found " + found(count_token.text));
    for (int i = 0; i < count; ++i) {
      const Token name = peek_token();
      const std::optional<ChannelType> type = channel_from_name(name.text);
      if (!type) {
        // A keyword, a brace or the end means the names ran out before the count did.
        const bool names_ran_out = name.text.empty() || name.text == "{" || name.text == "}" ||
                                   equals_ignoring_case(name.text, "JOINT") || equals_ignoring_case(name.text, "End") ||
                                   equals_ignoring_case(name.text, "OFFSET") || equals_ignoring_case(name.text, "CHANNELS") ||
                                   equals_ignoring_case(name.text, "MOTION") || equals_ignoring_case(name.text, "ROOT");
        if (names_ran_out)
          fail_at(BvhErrorCode::ChannelCountMismatch, count_token,
                  "CHANNELS says " + std::to_string(count) + " but " + std::to_string(i) + " channel names follow");
        fail_at(BvhErrorCode::UnknownChannel, name,
                "expected a channel name (Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation), found " + found(name.text));
      }
      next_token();
      if (std::find(joint.channels.begin(), joint.channels.end(), *type) != joint.channels.end())
        fail_at(BvhErrorCode::DuplicateChannel, name, "channel " + quote_token(name.text) + " given twice for " + quote_token(joint.name));
      joint.channels.push_back(*type);
    }
    const Token after = peek_token();
    if (channel_from_name(after.text))
      fail_at(BvhErrorCode::ChannelCountMismatch, after,
              "CHANNELS says " + std::to_string(count) + " but more channel names follow: " + quote_token(after.text));
    joint.first_column = clip().channel_count;
    clip().channel_count += count;
  }

  // ---- motion -----------------------------------------------------------------------------

  // "Frames:" or "Frames :" (any case); the value may stick to the colon ("Frames:10").
  std::string_view label_value(std::string_view label, BvhErrorCode missing, const std::string& expected) {
    const Token token = next_token();
    if (!starts_with_ignoring_case(token.text, label))
      fail_at(missing, token, "expected " + expected + ", found " + found(token.text));
    std::string_view rest = token.text.substr(label.size());
    if (rest.empty()) {
      if (peek_token().text == ":") next_token();
      else fail_at(missing, token, "expected " + expected + ", found " + found(token.text));
    } else if (rest[0] == ':') {
      rest.remove_prefix(1);
    } else {
      fail_at(missing, token, "expected " + expected + ", found " + found(token.text));
    }
    if (!rest.empty()) {
      value_line_ = token.line;
      value_column_ = token.column + static_cast<int>(token.text.size() - rest.size());
      return rest;
    }
    const Token value = next_token();
    value_line_ = value.line;
    value_column_ = value.column;
    return value.text;
  }

  void read_motion() {
    const std::string_view frames_text = label_value("Frames", BvhErrorCode::MissingFrameCount, "\"Frames:\" after MOTION");
    std::int64_t header_frames = -1;
    const char* frames_last = frames_text.data() + frames_text.size();
    const auto frames_parsed = std::from_chars(frames_text.data(), frames_last, header_frames);
    if (frames_text.empty() || frames_parsed.ec != std::errc() || frames_parsed.ptr != frames_last ||
        header_frames < 0 || header_frames > limits_.max_frames)
      fail(BvhErrorCode::InvalidFrameCount, value_line_, value_column_,
           "expected a frame count from 0 to " + std::to_string(limits_.max_frames) + ", found " + found(frames_text));
    const int frames_line = value_line_;
    const int frames_column = value_column_;

    const Token frame_word = next_token();
    if (!equals_ignoring_case(frame_word.text, "Frame"))
      fail_at(BvhErrorCode::MissingFrameTime, frame_word, "expected \"Frame Time:\", found " + found(frame_word.text));
    const std::string_view time_text = label_value("Time", BvhErrorCode::MissingFrameTime, "\"Frame Time:\"");
    const std::optional<double> frame_time = whole_token_number(time_text);
    if (!frame_time || !std::isfinite(*frame_time) || *frame_time <= 0)
      fail(BvhErrorCode::InvalidFrameTime, value_line_, value_column_,
           "expected a frame time in seconds greater than 0, found " + found(time_text));
    clip().frame_time = *frame_time;

    const std::int64_t channels = clip().channel_count;
    if (header_frames * channels > limits_.max_motion_values)
      fail(BvhErrorCode::MotionTooLarge, frames_line, frames_column,
           "Frames: " + std::to_string(header_frames) + " x " + std::to_string(channels) +
               " channels is more values than the limit of " + std::to_string(limits_.max_motion_values));

    skip_blanks();
    if (cursor_ != end_ && !is_line_end(*cursor_)) {
      const Token extra = rest_of_line();
      fail_at(BvhErrorCode::UnexpectedToken, extra, "expected the end of the Frame Time line, found " + found(extra.text));
    }
    read_rows(header_frames);
  }

  // The row-reading loop is the hot path: fast_float on the bytes in place, no tokens copied.
  void read_rows(std::int64_t header_frames) {
    const int channels = clip().channel_count;
    std::vector<double>& values = clip().values;
    if (channels > 0) {
      // Reserve from the header only as far as the remaining bytes could hold (each value
      // needs at least one digit and one separator): a lying header cannot allocate.
      const std::int64_t rows_that_fit = static_cast<std::int64_t>(end_ - cursor_) / (2 * channels) + 1;
      values.reserve(static_cast<std::size_t>(std::min(header_frames, rows_that_fit)) * channels);
    }
    const std::int64_t max_rows = channels > 0 ? limits_.max_motion_values / channels : limits_.max_frames;
    if (read_rows_in_two_halves(header_frames)) return;
    std::int64_t rows = 0;
    int first_extra_row_line = 0;
    std::int64_t extra_rows = 0;
    while (true) {
      // Skip the line ending and any blank lines before the next row.
      while (cursor_ != end_) {
        if (is_blank(*cursor_)) ++cursor_;
        else if (is_line_end(*cursor_)) consume_line_end();
        else break;
      }
      if (cursor_ == end_) break;
      if (channels == 0) {
        const Token extra = rest_of_line();
        fail(BvhErrorCode::RowTooLong, extra.line, extra.column,
             "expected no values (the hierarchy has no channels), found " + found(extra.text), static_cast<int>(rows));
      }
      if (rows >= max_rows)
        fail(BvhErrorCode::MotionTooLarge, line_, column_of(cursor_),
             "more motion values than the limit of " + std::to_string(limits_.max_motion_values), static_cast<int>(rows));
      if (rows == header_frames && channels > 0) {
        // Rows past Frames: are counted, not read: the header is what the file's exporter (and
        // every other reader, Assimp's too) calls the clip's length. See docs/bvh-reader.md, "Decisions".
        first_extra_row_line = line_;
        extra_rows = count_remaining_lines();
        break;
      }
      const std::size_t row_start = values.size();
      values.resize(row_start + static_cast<std::size_t>(channels));
      double* out = values.data() + row_start;
      if (!wide_rows_ || !read_row_wide(out, channels)) read_row(out, channels, rows);
      ++rows;
    }
    if (channels == 0) rows = header_frames;  // rows of no values leave nothing to count
    if (rows < header_frames)
      fail(BvhErrorCode::TooFewFrames, line_, column_of(cursor_),
           "expected " + std::to_string(header_frames) + " motion rows (Frames:), found " + std::to_string(rows));
    if (extra_rows > 0)
      warn(BvhWarningCode::ExtraFrames, first_extra_row_line, 1,
           "Frames: says " + std::to_string(header_frames) + " but " + std::to_string(extra_rows) +
               " more motion row(s) follow; they are ignored");
    clip().frame_count = static_cast<int>(rows);
  }

  // Big motion sections on two threads: the rows split at a line end near the middle, the
  // second half read by a helper thread, the first by this one. Only a fast path: unless both
  // halves are rows of the usual kind and together exactly Frames: of them with nothing after,
  // it returns false having changed nothing, and read_rows reads every row from the first, so
  // every message, warning and limit is the sequential one by construction.
  bool read_rows_in_two_halves(std::int64_t header_frames) {
    const int channels = clip().channel_count;
    if (channels == 0 || header_frames < 2 || !wide_rows_) return false;
    if (end_ - cursor_ < static_cast<std::ptrdiff_t>(options_.two_threads_from_bytes)) return false;
    const char* middle = cursor_ + (end_ - cursor_) / 2;
    while (middle != end_ && !is_line_end(*middle)) ++middle;
    if (middle == end_) return false;
    ++middle;  // just after a line end byte; a CR LF split there leaves the LF as a blank line
    RowsChunk first_half;
    RowsChunk second_half;
    first_half.values = std::move(clip().values);  // empty, with the capacity reserved for all rows
    std::thread helper;
    try {
      helper = std::thread(read_rows_chunk, middle, end_, text_.data(), end_, channels, header_frames, std::ref(second_half));
    } catch (const std::system_error&) {
      // No thread to be had: the rows are read on this one.
    }
    if (helper.joinable()) {
      read_rows_chunk(cursor_, middle, text_.data(), end_, channels, header_frames, first_half);
      helper.join();
    }
    std::vector<double>& values = clip().values;
    values = std::move(first_half.values);
    if (!first_half.usual || !second_half.usual || first_half.rows + second_half.rows != header_frames) {
      values.clear();
      return false;
    }
    values.insert(values.end(), second_half.values.begin(), second_half.values.end());
    cursor_ = end_;
    clip().frame_count = static_cast<int>(header_frames);
    return true;
  }

  // One row of `channels` values at the cursor, byte by byte: the reference for every value,
  // message and position. Leaves the cursor at the row's line end (or the end of the input).
  void read_row(double* out, int channels, std::int64_t rows) {
    for (int column = 0; column < channels; ++column) {
      while (cursor_ != end_ && is_blank(*cursor_)) ++cursor_;
      if (cursor_ == end_ || is_line_end(*cursor_))
        fail(BvhErrorCode::RowTooShort, line_, column_of(cursor_),
             "expected a number, found the end of the " + std::string(cursor_ == end_ ? "file" : "line") + " (the row has " +
                 std::to_string(column) + " of " + std::to_string(channels) + " values)",
             static_cast<int>(rows), clip().column_label(column));
      if (*cursor_ == '+' && cursor_ + 1 != end_ && cursor_[1] != '-' && cursor_[1] != '+') ++cursor_;
      const char* number_end = parse_plain_decimal(cursor_, end_, out[column]);
      if (number_end == nullptr) {  // the general case; a plain decimal is always finite
        number_end = parse_number(cursor_, end_, out[column]);
        if (number_end == nullptr) fail_number(column, rows);
        if (!std::isfinite(out[column]) && (number_end == end_ || is_space(*number_end)))
          fail(BvhErrorCode::NonFiniteNumber, line_, column_of(cursor_),
               "expected a finite number, found " + quote_token(std::string_view(cursor_, static_cast<std::size_t>(number_end - cursor_))),
               static_cast<int>(rows), clip().column_label(column));
      }
      if (number_end != end_ && !is_space(*number_end)) fail_number(column, rows);
      cursor_ = number_end;
    }
    while (cursor_ != end_ && is_blank(*cursor_)) ++cursor_;
    if (cursor_ != end_ && !is_line_end(*cursor_)) {
      const char* start = cursor_;
      while (cursor_ != end_ && !is_space(*cursor_)) ++cursor_;
      fail(BvhErrorCode::RowTooLong, line_, column_of(start),
           "expected the end of the row after " + std::to_string(channels) + " values, found " +
               quote_token(std::string_view(start, static_cast<std::size_t>(cursor_ - start))),
           static_cast<int>(rows));
    }
  }

  bool read_row_wide(double* out, int channels) {
    const char* line_end = read_wide_row(cursor_, text_.data(), end_, out, channels);
    if (line_end == nullptr) return false;
    cursor_ = line_end;
    return true;
  }


  // Non-blank lines from the cursor to the end of the input.
  std::int64_t count_remaining_lines() {
    std::int64_t count = 0;
    bool line_has_text = false;
    for (; cursor_ != end_; ++cursor_) {
      if (is_line_end(*cursor_)) {
        count += line_has_text ? 1 : 0;
        line_has_text = false;
      } else if (!is_blank(*cursor_)) {
        line_has_text = true;
      }
    }
    return count + (line_has_text ? 1 : 0);
  }

  [[noreturn]] void fail_number(int column, std::int64_t row) {
    const char* start = cursor_;
    const char* stop = cursor_;
    while (stop != end_ && !is_space(*stop)) ++stop;
    const std::string_view token(start, static_cast<std::size_t>(stop - start));
    const bool has_control = std::any_of(token.begin(), token.end(), is_control);
    fail(has_control ? BvhErrorCode::InvalidByte : BvhErrorCode::ExpectedNumber, line_, column_of(start),
         "expected a number, found " + quote_token(token), static_cast<int>(row), clip().column_label(column));
  }

  std::string_view text_;
  const BvhLimits& limits_;
  const detail::RowReading options_;
  const bool wide_rows_;  // false: every row byte by byte (the reference of the differential tests)
  const char* cursor_;
  const char* end_;
  const char* line_start_;
  int line_ = 1;
  int value_line_ = 0;
  int value_column_ = 0;
  std::set<std::string> joint_names_;
  BvhReadResult result_;
};

}  // namespace

BvhReadResult read_bvh(std::string_view text, std::string_view source_name, const BvhLimits& limits) {
  return Reader(text, source_name, limits, detail::RowReading{}).run();
}

namespace detail {
BvhReadResult read_bvh_byte_by_byte(std::string_view text, std::string_view source_name, const BvhLimits& limits) {
  return Reader(text, source_name, limits, RowReading{false, 0}).run();
}
BvhReadResult read_bvh_with(std::string_view text, std::string_view source_name, const BvhLimits& limits,
                            const RowReading& options) {
  return Reader(text, source_name, limits, options).run();
}
}  // namespace detail

BvhReadResult read_bvh_file(const std::filesystem::path& path, const BvhLimits& limits) {
  const std::string name = path.string();
  const auto unreadable = [&](const std::string& why) {
    BvhReadResult result;
    BvhError error;
    error.file = name;
    error.message = "cannot read the file: " + why;
    error.code = BvhErrorCode::FileUnreadable;
    result.error = std::move(error);
    return result;
  };
  std::error_code status;
  if (!std::filesystem::is_regular_file(path, status))
    return unreadable(std::filesystem::exists(path, status) ? "not a regular file" : "no such file");
  const std::uintmax_t size = std::filesystem::file_size(path, status);
  if (status) return unreadable(status.message());
  if (size > limits.max_input_bytes) {
    BvhReadResult result;
    BvhError error;
    error.file = name;
    error.message = "file of " + std::to_string(size) + " bytes is larger than the limit of " +
                    std::to_string(limits.max_input_bytes);
    error.code = BvhErrorCode::InputTooLarge;
    result.error = std::move(error);
    return result;
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) return unreadable("cannot open it");
  std::string text(static_cast<std::size_t>(size), '\0');
  file.read(text.data(), static_cast<std::streamsize>(size));
  if (file.gcount() != static_cast<std::streamsize>(size)) return unreadable("read stopped early");
  return read_bvh(text, name, limits);
}

}  // namespace keyscope::motion
