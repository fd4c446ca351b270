// Background work that must never slow a frame and that nobody waits for (hybrid's
// anticipated variants): its thread runs at idle priority, on a core nothing else wants. On
// lavapipe the frames' own threads (the queue's, the rasterizer's) then keep both cores. Not
// for work that was asked for: with the machine busy elsewhere it may wait indefinitely, so
// whoever comes to need it either does the work again at normal priority (a frame) or raises
// the thread back (the exit, IdleThread::raise), and where the system refuses, does not wait.
#pragma once
#include <cstdint>
#include <mutex>

namespace tp3 {

// The calling thread only, from now on (Linux: SCHED_IDLE). Best effort: where the system
// refuses, the thread keeps its priority.
void lowerThisThreadToIdle();

// One worker thread at idle priority, shared between the worker and whoever may need it back.
class IdleThread {
public:
    // On the worker, before its work: lowers it (lowerThisThreadToIdle) and records it, unless
    // raise came first.
    void enter();
    // On the worker, when its work is done (its thread may then end and its id be reused).
    void leave();
    // Not done yet (made, and its work not finished).
    bool running() const;
    // From any thread: the worker back to normal priority if it runs at idle priority, or kept
    // at normal priority if it has not entered yet. Linux lets an unprivileged thread leave
    // SCHED_IDLE only within RLIMIT_NICE (0 by default): false when refused (it stays idle).
    bool raise();

private:
    mutable std::mutex mu_;
    bool lowered_ = false, done_ = false, raised_ = false;
    std::uint64_t thread_ = 0;  // the worker's pthread_t while lowered_ and not done_
};

}  // namespace tp3
