#include "keyscope/extract/cubic.hpp"

#include "keyscope/base/parallel.hpp"

#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/extract/rotation.hpp"

namespace keyscope::extract {

std::array<double, 4> hermite_basis(double s) {
  const double s2 = s * s;
  const double s3 = s2 * s;
  return {2.0 * s3 - 3.0 * s2 + 1.0, s3 - 2.0 * s2 + s, -2.0 * s3 + 3.0 * s2, s3 - s2};
}

std::array<double, 2> fit_hermite_tangents(const double* samples, int stride, int length) {
  const double first = samples[0];
  const double last = samples[static_cast<long>(length) * stride];
  const double chord = (last - first) / length;
  // With both tangents at the chord's slope the Hermite is the chord; write the tangents as
  // chord + d and fit d to the chord's residual r: r(s) ~ u(s) d_out + v(s) d_in, with
  // u = L h10(s) = L s (1 - s)^2 and v = L h11(s) = -L s^2 (1 - s). The normal equations:
  double uu = 0.0, uv = 0.0, vv = 0.0, ur = 0.0, vr = 0.0;
  for (int k = 1; k < length; ++k) {
    const double s = static_cast<double>(k) / length;
    const double u = length * s * (1.0 - s) * (1.0 - s);
    const double v = -length * s * s * (1.0 - s);
    const double r = samples[static_cast<long>(k) * stride] - first - s * (last - first);
    uu += u * u;
    uv += u * v;
    vv += v * v;
    ur += u * r;
    vr += v * r;
  }
  if (length >= 3) {  // two or more interior frames: u and v are independent there
    const double det = uu * vv - uv * uv;
    return {chord + (vv * ur - uv * vr) / det, chord + (uu * vr - uv * ur) / det};
  }
  if (length == 2) {  // one frame: the least-norm d that fits it exactly
    const double norm = uu + vv;
    return {chord + ur / norm, chord + vr / norm};
  }
  return {chord, chord};
}

bool has_rotation_curve(const base::JointChannels& joint) {
  if (joint.rotation_count != 3) return false;
  const auto& order = joint.rotation_order;
  if (order[0] == order[1] || order[1] == order[2] || order[0] == order[2]) return false;
  for (base::Axis axis : order)
    if (joint.rotation_column[static_cast<std::size_t>(axis)] < 0) return false;
  return true;
}

std::vector<Eigen::Matrix<double, Eigen::Dynamic, 4>> continuous_quaternions(const base::MotionData& motion,
                                                                          base::WorkerPool* workers) {
  const int frames = motion.frame_count();
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, 4>> out(motion.joints.size());
  base::for_each_block(workers, motion.joints.size(), 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t j = begin; j < end; ++j) {
      const base::JointChannels& joint = motion.joints[j];
      if (!has_rotation_curve(joint)) continue;
      Eigen::Matrix<double, Eigen::Dynamic, 4>& q = out[j];
      q.resize(frames, 4);
      for (int f = 0; f < frames; ++f) {
        const Eigen::Quaterniond rotation = joint_quaternion(joint, motion.channels.row(f).data());
        Eigen::RowVector4d c(rotation.x(), rotation.y(), rotation.z(), rotation.w());
        // q and -q are one rotation; the curve needs the one that moves least from the last frame.
        const bool flip = f == 0 ? c[3] < 0.0 : c.dot(q.row(f - 1)) < 0.0;
        q.row(f) = flip ? Eigen::RowVector4d(-c) : c;
      }
    }
  });
  return out;
}

namespace {

// Values at the keys and fitted tangents of `columns` columns of `samples` (frames x columns).
template <int Columns>
void fit_curve(const Eigen::Matrix<double, Eigen::Dynamic, Columns, Eigen::RowMajor>& samples, const base::KeySet& keys,
               Eigen::Matrix<double, Eigen::Dynamic, Columns>& value, Eigen::Matrix<double, Eigen::Dynamic, Columns>& in,
               Eigen::Matrix<double, Eigen::Dynamic, Columns>& out) {
  const auto count = static_cast<Eigen::Index>(keys.size());
  value.resize(count, Columns);
  in = Eigen::Matrix<double, Eigen::Dynamic, Columns>::Zero(count, Columns);
  out = Eigen::Matrix<double, Eigen::Dynamic, Columns>::Zero(count, Columns);
  for (Eigen::Index k = 0; k < count; ++k) value.row(k) = samples.row(keys[static_cast<std::size_t>(k)]);
  for (Eigen::Index k = 0; k + 1 < count; ++k) {
    const int a = keys[static_cast<std::size_t>(k)];
    const int b = keys[static_cast<std::size_t>(k + 1)];
    for (int c = 0; c < Columns; ++c) {
      const std::array<double, 2> tangents = fit_hermite_tangents(samples.data() + static_cast<long>(a) * Columns + c, Columns, b - a);
      out(k, c) = tangents[0];
      in(k + 1, c) = tangents[1];
    }
  }
}

}  // namespace

std::vector<JointCurve> cubic_curves(const base::MotionData& motion, const base::KeySet& keys,
                                     base::WorkerPool* workers) {
  check_key_set(keys, motion.frame_count());
  const int frames = motion.frame_count();
  const std::vector<Eigen::Matrix<double, Eigen::Dynamic, 4>> quaternions = continuous_quaternions(motion, workers);
  std::vector<JointCurve> curves(motion.joints.size());
  base::for_each_block(workers, motion.joints.size(), 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t j = begin; j < end; ++j) {
      const base::JointChannels& joint = motion.joints[j];
      JointCurve& curve = curves[j];
      curve.joint = static_cast<int>(j);
      if (has_rotation_curve(joint)) {
        const Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> rows = quaternions[j];
        fit_curve<4>(rows, keys, curve.rotation, curve.rotation_in, curve.rotation_out);
      }
      bool has_position = false;
      for (int column : joint.position_column) has_position = has_position || column >= 0;
      if (has_position) {
        Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> rows =
            Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>::Zero(frames, 3);
        for (int axis = 0; axis < 3; ++axis) {
          const int column = joint.position_column[static_cast<std::size_t>(axis)];
          if (column >= 0) rows.col(axis) = motion.channels.col(column);
        }
        fit_curve<3>(rows, keys, curve.translation, curve.translation_in, curve.translation_out);
      }
    }
  });
  return curves;
}

}  // namespace keyscope::extract
