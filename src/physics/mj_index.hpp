#pragma once
// Private to the physics module: MuJoCo's arrays hold `n` numbers for each element (a body's
// position 3, its rotation matrix 9, a weld's data mjNEQDATA): where element i's begin.
#include <cstddef>

namespace llmbt::physics::detail {

inline std::ptrdiff_t slot(int n, int i) { return static_cast<std::ptrdiff_t>(n) * i; }

}  // namespace llmbt::physics::detail
