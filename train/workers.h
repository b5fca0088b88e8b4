#pragma once
// Data-parallel training on forked processes (docs/training.md, "Two worker processes"). Each
// worker computes the gradient of its share of the step's batch; the gradients are averaged
// through shared memory, and every worker takes the same Adam step on the same average, so the
// parameters stay equal bit for bit without being sent. Processes, not threads: on this machine
// two one-thread trainers run side by side at full speed each, where one trainer with two torch
// threads is slower than with one.
//
// Rank 0 is the process that made the group: it alone decides when to stop (the time budget,
// Ctrl-C), validates, logs, checkpoints and exports; it publishes each step's plan, which the
// other ranks follow. If a worker dies, rank 0 stops the others and goes on alone.
#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

#include <torch/torch.h>

namespace neumip::train {

// What rank 0 decides at the top of each step and every rank follows.
struct StepPlan {
    int64_t step = 0;
    double progress = 0;  // f of the schedules (progressOf)
    bool stop = false;
};

class WorkerGroup {
public:
    // Forks workers - 1 processes sharing `parameters`' layout (workers 1: none, and every call
    // below is the single-process identity). Throws when the shared memory or a fork fails.
    WorkerGroup(int workers, std::vector<torch::Tensor> parameters);
    ~WorkerGroup();  // rank 0: stops and reaps the workers still running
    WorkerGroup(const WorkerGroup&) = delete;
    WorkerGroup& operator=(const WorkerGroup&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }  // the processes training now
    // The samples [first, first + count) of a step's batch of `batch` are this rank's.
    int64_t shareBegin(int64_t batch) const { return batch * rank_ / size_; }
    int64_t shareEnd(int64_t batch) const { return batch * (rank_ + 1) / size_; }

    // Rank 0's plan, given to every rank.
    StepPlan sharePlan(const StepPlan& plan);
    // Replaces each parameter's gradient by the mean over the ranks (undefined counts as zero;
    // a parameter gets one where any rank has one) and returns the mean of the ranks' losses,
    // NaN when any of them is not finite.
    double averageGradients(double loss);
    // Whether every rank holds the same parameters (a checksum per rank, compared on rank 0).
    bool parametersAgree();
    // Rank > 0: leaves the process, skipping the destructors of what it shares with rank 0.
    [[noreturn]] void exitWorker(int code);

    // Set on rank 0 when a worker was lost: what happened, for the log and the provenance.
    const std::string& lostMessage() const { return lost_; }
    int64_t lostAtStep() const { return lostAtStep_; }

private:
    struct Shared;
    bool barrier();  // false: a worker was lost (rank 0 then trains alone)
    void loseWorkers(const std::string& why);

    std::vector<torch::Tensor> parameters_;
    std::vector<int64_t> offsets_;  // of each parameter in a rank's gradient slot, in floats
    int64_t floats_ = 0;
    int rank_ = 0, size_ = 1, phase_ = 0;
    bool finished_ = false;  // parametersAgree ran: the workers are leaving by themselves
    pid_t parent_ = 0;
    std::vector<pid_t> children_;
    Shared* shared_ = nullptr;
    size_t mappedBytes_ = 0;
    float* gradients_ = nullptr;    // [size][floats_]
    uint8_t* defined_ = nullptr;    // [size][parameters]
    std::string lost_;
    int64_t lostAtStep_ = -1, step_ = 0;
};

}  // namespace neumip::train
