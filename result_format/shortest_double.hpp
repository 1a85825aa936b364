#pragma once
// The shortest decimal text that reads back to the same double, exactly as
// std::to_chars(first, last, v) writes it (fixed or scientific, whichever
// is shorter, fixed on a tie), at a fraction of libstdc++'s cost: the
// digits come from Dragonbox (Debian's libfmt), the layout is ours. Results
// files hold millions of reals, and this was an eighth of a sweep's work.

namespace sarbench {

// Writes v at `at` and returns the end. It may store up to 34 characters
// (fewer are kept); give it room for kShortestRoom.
inline constexpr int kShortestRoom = 40;
char* write_shortest(char* at, double v);

}  // namespace sarbench
