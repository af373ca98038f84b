#include "keyscope/base/motion_data.hpp"

#include <algorithm>

namespace keyscope::base {

std::vector<int> MotionData::rotation_columns() const {
  std::vector<int> columns;
  for (const JointChannels& joint : joints)
    for (int column : joint.rotation_column)
      if (column >= 0) columns.push_back(column);
  std::sort(columns.begin(), columns.end());
  return columns;
}

}  // namespace keyscope::base
