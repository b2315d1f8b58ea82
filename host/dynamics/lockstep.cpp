#include "host/dynamics/lockstep.hpp"

#include <sys/mman.h>
#include <unistd.h>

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
  for (size_t k = 0; k < members_.size(); ++k) resume(int(k));
  step_waiting_tasks();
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

void Lockstep::step_waiting_tasks() {
  std::vector<StepRequest> requests;
  std::vector<int> stepped;
  for (;;) {
    requests.clear();
    stepped.clear();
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
      if (members_[k]->task == nullptr) continue;
      stepped.push_back(int(k));
      requests.push_back(members_[k]->task->simulation().begin_step());
    }
    if (requests.empty()) return;  // every job has ended
    DemCore::step_together(requests);
    ++batched_steps_;
    sample_steps_ += (long long)requests.size();
    for (size_t q = 0; q < requests.size(); ++q) {
      Member& m = *members_[stepped[q]];
      try {
        if (requests[q].error) std::rethrow_exception(requests[q].error);
        m.task->simulation().end_step(requests[q].totals);
        m.task->after_step();
      } catch (...) {
        m.task_error = std::current_exception();
      }
      if (m.task_error || m.task->finished()) {
        m.task = nullptr;
        resume(stepped[q]);  // the job goes on to its next task, or ends
      }
    }
  }
}

}  // namespace cohdem
