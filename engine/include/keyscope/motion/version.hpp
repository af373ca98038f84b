#pragma once
namespace keyscope {
const char* version();
}
