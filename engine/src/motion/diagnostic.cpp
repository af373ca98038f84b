#include "keyscope/motion/diagnostic.hpp"

#include <array>

namespace keyscope::motion {

std::string_view error_code_name(BvhErrorCode code) {
  switch (code) {
    case BvhErrorCode::FileUnreadable: return "file_unreadable";
    case BvhErrorCode::InputTooLarge: return "input_too_large";
    case BvhErrorCode::EmptyInput: return "empty_input";
    case BvhErrorCode::ByteOrderMark: return "byte_order_mark";
    case BvhErrorCode::InvalidByte: return "invalid_byte";
    case BvhErrorCode::MissingHierarchy: return "missing_hierarchy";
    case BvhErrorCode::MissingRoot: return "missing_root";
    case BvhErrorCode::UnexpectedToken: return "unexpected_token";
    case BvhErrorCode::MissingName: return "missing_name";
    case BvhErrorCode::NameTooLong: return "name_too_long";
    case BvhErrorCode::MissingOpenBrace: return "missing_open_brace";
    case BvhErrorCode::UnclosedBrace: return "unclosed_brace";
    case BvhErrorCode::UnmatchedCloseBrace: return "unmatched_close_brace";
    case BvhErrorCode::MissingOffset: return "missing_offset";
    case BvhErrorCode::DuplicateOffset: return "duplicate_offset";
    case BvhErrorCode::DuplicateChannels: return "duplicate_channels";
    case BvhErrorCode::DefinitionAfterChild: return "definition_after_child";
    case BvhErrorCode::ExpectedNumber: return "expected_number";
    case BvhErrorCode::NonFiniteNumber: return "non_finite_number";
    case BvhErrorCode::InvalidChannelCount: return "invalid_channel_count";
    case BvhErrorCode::ChannelCountMismatch: return "channel_count_mismatch";
    case BvhErrorCode::UnknownChannel: return "unknown_channel";
    case BvhErrorCode::DuplicateChannel: return "duplicate_channel";
    case BvhErrorCode::InvalidEndSite: return "invalid_end_site";
    case BvhErrorCode::NestingTooDeep: return "nesting_too_deep";
    case BvhErrorCode::TooManyJoints: return "too_many_joints";
    case BvhErrorCode::MissingMotion: return "missing_motion";
    case BvhErrorCode::MissingFrameCount: return "missing_frame_count";
    case BvhErrorCode::InvalidFrameCount: return "invalid_frame_count";
    case BvhErrorCode::MissingFrameTime: return "missing_frame_time";
    case BvhErrorCode::InvalidFrameTime: return "invalid_frame_time";
    case BvhErrorCode::MotionTooLarge: return "motion_too_large";
    case BvhErrorCode::RowTooShort: return "row_too_short";
    case BvhErrorCode::RowTooLong: return "row_too_long";
    case BvhErrorCode::TooFewFrames: return "too_few_frames";
  }
  return "unknown";
}

std::string_view warning_code_name(BvhWarningCode code) {
  switch (code) {
    case BvhWarningCode::ExtraFrames: return "extra_frames";
    case BvhWarningCode::DuplicateJointName: return "duplicate_joint_name";
    case BvhWarningCode::MultipleRoots: return "multiple_roots";
  }
  return "unknown";
}

std::string Diagnostic::to_string(std::string_view severity) const {
  std::string text = file;
  if (line > 0) {
    text += ':' + std::to_string(line);
    if (column > 0) text += ':' + std::to_string(column);
  }
  text += ": ";
  if (!severity.empty()) {
    text += severity;
    text += ": ";
  }
  if (frame >= 0) text += "frame " + std::to_string(frame) + ", ";
  if (!channel.empty()) text += channel + ": ";
  text += message;
  return text;
}

}  // namespace keyscope::motion
