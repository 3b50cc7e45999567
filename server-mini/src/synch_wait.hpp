#pragma once
// The synch-mode wait for a trainer or an online coach with its eye on (it gets (think) and is
// waited for like a player). Private to server-mini.

namespace unison::server {

struct SynchWait {
  bool done = false;  ///< (done) received this synch cycle
  int misses = 0;     ///< consecutive waited cycles without (done)

  /// Ends a synch cycle: counts a miss when it was waited for and said nothing. True when it has
  /// missed `max_misses` cycles in a row and is given up (no longer waited for).
  bool end_cycle(bool waited, int max_misses) {
    if (waited) {
      if (done)
        misses = 0;
      else
        ++misses;
    }
    done = false;
    return misses >= max_misses;
  }
};

}  // namespace unison::server
