#include "keyscope/motion/version.hpp"
namespace keyscope {
const char* version() { return "0.1.0"; }
}
