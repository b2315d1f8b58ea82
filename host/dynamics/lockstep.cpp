#include "host/dynamics/lockstep.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <stdexcept>

#include "host/dynamics/interruption.hpp"
#include "host/dynamics/simulation.hpp"

namespace cohdem {
namespace {

// A job's stack: reserved, committed only as it is touched, with a guard page below it so that an
// overflow is a fault, not a corruption.
constexpr size_t kStackBytes = size_t(64) << 20;

}  // namespace

Lockstep::~Lockstep() { release_stacks(); }

void Lockstep::release_stacks() {
  for (auto& m : members_)
    if (m->stack) munmap(m->stack, kStackBytes);
  members_.clear();
}

void Lockstep::entry(unsigned high, unsigned low) {
  auto* self = reinterpret_cast<Lockstep*>((std::uintptr_t(high) << 32) | std::uintptr_t(low));
  Member& m = *self->members_[self->current_];
  try {
    (*m.job)();
  } catch (...) {
    m.job_error = std::current_exception();
  }
}  // returning resumes the scheduler (uc_link)

void Lockstep::resume(int member) {
  current_ = member;
  if (swapcontext(&scheduler_, &members_[member]->context) != 0)
    throw std::runtime_error("Lockstep: swapcontext failed");
  current_ = kScheduler;
}

void Lockstep::run(const std::vector<std::function<void()>>& jobs) {
  if (current_ != kScheduler) throw std::logic_error("Lockstep::run called from one of its jobs");
  release_stacks();
  const size_t page = size_t(sysconf(_SC_PAGESIZE));
  for (const auto& job : jobs) {
    auto m = std::make_unique<Member>();
    m->job = &job;
    m->stack = mmap(nullptr, kStackBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (m->stack == MAP_FAILED) {
      m->stack = nullptr;
      throw std::runtime_error("Lockstep: no memory for a sample's stack");
    }
    mprotect(m->stack, page, PROT_NONE);
    getcontext(&m->context);
    m->context.uc_stack.ss_sp = m->stack;
    m->context.uc_stack.ss_size = kStackBytes;
    m->context.uc_link = &scheduler_;
    const auto address = reinterpret_cast<std::uintptr_t>(this);
    makecontext(&m->context, reinterpret_cast<void (*)()>(&Lockstep::entry), 2, unsigned(address >> 32),
                unsigned(address & 0xffffffffu));
    members_.push_back(std::move(m));
  }
  // Each job runs to its first task (or its end) in turn, then the waiting tasks are stepped.
  const auto start = std::chrono::steady_clock::now();
  for (size_t k = 0; k < members_.size(); ++k) resume(int(k));
  step_waiting_tasks();
  run_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const auto& m : members_)
    if (m->job_error) std::rethrow_exception(m->job_error);
}

void Lockstep::step_until_finished(SteppingTask& task) {
  if (current_ == kScheduler) throw std::logic_error("Lockstep: a task from outside its jobs");
  if (task.finished()) return;
  Member& m = *members_[current_];
  m.task = &task;
  if (swapcontext(&m.context, &scheduler_) != 0) throw std::runtime_error("Lockstep: swapcontext failed");
  if (m.task_error) {  // back here when the task has ended
    const std::exception_ptr error = m.task_error;
    m.task_error = nullptr;
    std::rethrow_exception(error);
  }
}

// Each round steps every waiting task: those the team path can take, several steps each in one
// team launch (kernels/team_steps.hpp), the others one step each in the device-wide launches.
void Lockstep::step_waiting_tasks() {
  std::vector<StepRequest> requests;
  std::vector<TeamRequest> team_requests;
  std::vector<int> stepped, team_stepped;
  for (;;) {
    requests.clear();
    team_requests.clear();
    stepped.clear();
    team_stepped.clear();
    if (stop_requested() != 0) {  // every waiting task ends here, each job to handle it
      for (size_t k = 0; k < members_.size(); ++k) {
        Member& m = *members_[k];
        if (m.task == nullptr) continue;
        try {
          stop_if_requested();
        } catch (...) {
          m.task_error = std::current_exception();
        }
        m.task = nullptr;
        resume(int(k));
      }
    }
    for (size_t k = 0; k < members_.size(); ++k) {
      SteppingTask* task = members_[k]->task;
      if (task == nullptr) continue;
      if (const long long steps = task->simulation().team_steps_for(*task); steps > 0) {
        team_stepped.push_back(int(k));
        team_requests.push_back(task->simulation().begin_team_steps(steps));
      } else {
        stepped.push_back(int(k));
        requests.push_back(task->simulation().begin_step());
      }
    }
    if (requests.empty() && team_requests.empty()) return;  // every job has ended
    const auto launched = std::chrono::steady_clock::now();
    if (!team_requests.empty()) DemCore::step_in_teams(team_requests);
    if (!requests.empty()) DemCore::step_together(requests);
    launch_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - launched).count();
    ++batched_steps_;
    // The samples' own work, each job resumed once its task has ended.
    const auto after = [&](int member, const std::function<long long()>& finish_steps) {
      Member& m = *members_[member];
      try {
        const long long steps = finish_steps();
        sample_steps_ += steps;
        m.task->after_steps(steps);
      } catch (...) {
        m.task_error = std::current_exception();
      }
      if (m.task_error || m.task->finished()) {
        m.task = nullptr;
        resume(member);  // the job goes on to its next task, or ends
      }
    };
    for (size_t q = 0; q < team_requests.size(); ++q)
      after(team_stepped[q],
            [&] { return members_[team_stepped[q]]->task->simulation().end_team_steps(team_requests[q]); });
    for (size_t q = 0; q < requests.size(); ++q)
      after(stepped[q], [&]() -> long long {
        if (requests[q].error) std::rethrow_exception(requests[q].error);
        members_[stepped[q]]->task->simulation().end_step(requests[q].totals);
        return 1;
      });
  }
}

}  // namespace cohdem
