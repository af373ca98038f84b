#pragma once
// What the BVH reader reports: one error (reading stops there) or a clip, plus warnings in both
// cases. Every message names the source, the 1-based line and column, and inside MOTION the
// 0-based frame and the channel ("LeftForeArm.Zrotation").

#include <string>
#include <string_view>

namespace keyscope::motion {

// Every distinct error the reader gives. The corpus in tests/corpus/ is keyed on these, so the
// names and meanings are stable: add new codes at the end, never renumber or reuse one.
enum class BvhErrorCode {
  FileUnreadable,        // the file could not be opened or read
  InputTooLarge,         // more bytes than BvhLimits::max_input_bytes
  EmptyInput,            // no bytes, or only whitespace
  ByteOrderMark,         // starts with a UTF-8/UTF-16 byte-order mark
  InvalidByte,           // a NUL or other control byte where text was expected
  MissingHierarchy,      // the first word is not HIERARCHY
  MissingRoot,           // HIERARCHY is not followed by ROOT
  UnexpectedToken,       // a word that does not fit the grammar where it stands
  MissingName,           // ROOT or JOINT without a name
  NameTooLong,           // a name longer than BvhLimits::max_name_length
  MissingOpenBrace,      // ROOT/JOINT/End Site not followed by '{'
  UnclosedBrace,         // the input (or MOTION) comes before a joint's closing '}'
  UnmatchedCloseBrace,   // a '}' with no open joint
  MissingOffset,         // a joint or end site without OFFSET
  DuplicateOffset,       // OFFSET given twice in one joint
  DuplicateChannels,     // CHANNELS given twice in one joint
  DefinitionAfterChild,  // OFFSET or CHANNELS after the joint's first child
  ExpectedNumber,        // a number was expected; the token is not one (whole token consumed)
  NonFiniteNumber,       // NaN, infinity, or a value beyond the range of double
  InvalidChannelCount,   // the CHANNELS count is not an integer in 0..6
  ChannelCountMismatch,  // the CHANNELS count differs from the channel names that follow
  UnknownChannel,        // not one of X/Y/Z position/rotation
  DuplicateChannel,      // the same channel twice on one joint
  InvalidEndSite,        // an End Site with CHANNELS or children
  NestingTooDeep,        // deeper than BvhLimits::max_depth
  TooManyJoints,         // more joints + end sites than BvhLimits::max_joints
  MissingMotion,         // the hierarchy is not followed by MOTION
  MissingFrameCount,     // MOTION is not followed by "Frames:"
  InvalidFrameCount,     // Frames: is not an integer in 0..BvhLimits::max_frames
  MissingFrameTime,      // "Frames: N" is not followed by "Frame Time:"
  InvalidFrameTime,      // Frame Time is 0, negative, or not a finite number
  MotionTooLarge,        // frames x channels beyond BvhLimits::max_motion_values
  RowTooShort,           // a motion row ends before every channel has a value
  RowTooLong,            // a motion row has more values than there are channels
  TooFewFrames,          // fewer motion rows than Frames: says
};

// Everything the reader may warn about; the clip is still read.
enum class BvhWarningCode {
  ExtraFrames,         // more motion rows than Frames: says (the rows past it are ignored)
  DuplicateJointName,  // two ROOT/JOINTs with the same name (find_joint gives the first)
  MultipleRoots,       // more than one ROOT (all are read; each is a root of the clip)
};

// A stable snake_case name for each code ("row_too_short"), for corpora, JSON and tests.
std::string_view error_code_name(BvhErrorCode code);
std::string_view warning_code_name(BvhWarningCode code);

// Where and what. line and column are 1-based (column counts bytes); 0 when unknown (e.g. a
// file that cannot be opened). frame is 0-based, -1 outside MOTION rows; channel is the
// column label ("LeftForeArm.Zrotation"), empty when no single channel is concerned.
struct Diagnostic {
  std::string file;
  int line = 0;
  int column = 0;
  int frame = -1;
  std::string channel;
  std::string message;  // "expected a number, found \"0.0-7.5\""

  // "01_03.bvh:1390:412: frame 1203, LeftForeArm.Zrotation: expected a number, found "0.0-7.5"";
  // with a severity ("error") it comes after the location, as compilers print it:
  // "01_03.bvh:1390:412: error: frame 1203, ...".
  std::string to_string(std::string_view severity = {}) const;
};

struct BvhError : Diagnostic {
  BvhErrorCode code = BvhErrorCode::UnexpectedToken;
};

struct BvhWarning : Diagnostic {
  BvhWarningCode code = BvhWarningCode::ExtraFrames;
};

}  // namespace keyscope::motion
