#pragma once
// SIGINT and SIGTERM as requests to stop (host/dynamics/interruption.hpp): `cohdem run` finishes
// the step (and any write) under way, says where it stopped and how to resume, and exits 130 or
// 143. A repeated signal changes nothing; SIGKILL stops at once (and the run resumes all the same).
namespace cohdem::app {

void catch_stop_signals();

}  // namespace cohdem::app
