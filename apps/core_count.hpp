#pragma once
// How many cores this process may use, and how many of them are idle now. The OpenMP threads of
// a kernel launch wait for each other at its end: one thread sharing its core with another busy
// process holds up all of them, and a 2-thread run beside one CPU-bound process goes several
// times slower than a 1-thread run (docs/PERFORMANCE.md, "Under load"). The thread count a
// command chooses by itself is therefore the count of idle cores, measured at its start.
namespace cohdem::app {

// The cores of this process's CPU affinity mask (all online cores when it cannot be read).
int usable_cores();

// The usable cores less the ones other processes kept busy over `sample_seconds`, read from
// /proc/stat; at least 1. Returns usable_cores() when /proc/stat cannot be read.
int idle_cores(double sample_seconds = 0.2);

}  // namespace cohdem::app
