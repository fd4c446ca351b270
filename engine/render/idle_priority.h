// Background work that must never slow a frame and that nobody waits for (hybrid's
// anticipated variants): its thread runs at idle priority, on a core nothing else wants. On
// lavapipe the frames' own threads (the queue's, the rasterizer's) then keep both cores. Not
// for work that was asked for: with the machine busy elsewhere it may wait indefinitely.
#pragma once

namespace tp3 {

// The calling thread only, from now on (Linux: SCHED_IDLE). Best effort: where the system
// refuses, the thread keeps its priority.
void lowerThisThreadToIdle();

}  // namespace tp3
