#include "train/workers.h"

#include <semaphore.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <new>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

namespace neumip::train {
namespace {

constexpr int kMaxWorkers = 16;
// How long a rank waits at a barrier before it checks that the others are alive.
constexpr long kLivenessCheckNanoseconds = 200'000'000;

std::string describeExit(int status) {
    if (WIFEXITED(status)) return fmt::format("exited with status {}", WEXITSTATUS(status));
    if (WIFSIGNALED(status)) return fmt::format("was killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
    return "stopped";
}

uint64_t checksumOf(const std::vector<torch::Tensor>& parameters) {
    uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a over 32-bit words: equal bits, equal sums
    for (const torch::Tensor& p : parameters) {
        const torch::Tensor c = p.detach().contiguous();
        const uint32_t* w = static_cast<const uint32_t*>(c.data_ptr());
        for (int64_t k = 0; k < c.numel(); ++k) h = (h ^ w[k]) * 0x100000001b3ull;
    }
    return h;
}

}  // namespace

struct WorkerGroup::Shared {
    // Two semaphores used in turn: a rank released from one barrier and already at the next
    // cannot take a wake-up meant for a rank still leaving the first.
    sem_t released[2];
    std::atomic<int> arrived{0};
    StepPlan plan;
    double loss[kMaxWorkers];
    uint64_t checksum[kMaxWorkers];
};

WorkerGroup::WorkerGroup(int workers, std::vector<torch::Tensor> parameters) : parameters_(std::move(parameters)) {
    if (workers < 1 || workers > kMaxWorkers)
        throw std::invalid_argument(fmt::format("--workers {}: between 1 and {}", workers, kMaxWorkers));
    for (const torch::Tensor& p : parameters_) {
        if (p.scalar_type() != torch::kFloat) throw std::invalid_argument("WorkerGroup: float parameters only");
        offsets_.push_back(floats_);
        floats_ += p.numel();
    }
    if (workers == 1) return;

    const size_t header = (sizeof(Shared) + 63) / 64 * 64;
    const size_t definedBytes = (size_t(workers) * parameters_.size() + 63) / 64 * 64;
    mappedBytes_ = header + definedBytes + size_t(workers) * size_t(floats_) * sizeof(float);
    void* memory = mmap(nullptr, mappedBytes_, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (memory == MAP_FAILED) throw std::system_error(errno, std::generic_category(), "shared memory for the workers");
    shared_ = new (memory) Shared;
    for (sem_t& s : shared_->released)
        if (sem_init(&s, /*pshared*/ 1, 0) != 0) throw std::system_error(errno, std::generic_category(), "sem_init");
    defined_ = static_cast<uint8_t*>(memory) + header;
    gradients_ = reinterpret_cast<float*>(defined_ + definedBytes);

    parent_ = getpid();
    size_ = workers;
    for (int r = 1; r < workers; ++r) {
        std::fflush(nullptr);  // nothing buffered is written twice
        const pid_t pid = fork();
        if (pid < 0) {
            const int error = errno;
            loseWorkers("");
            throw std::system_error(error, std::generic_category(), "fork of a training worker");
        }
        if (pid == 0) {
            rank_ = r;
            children_.clear();
            prctl(PR_SET_PDEATHSIG, SIGKILL);   // rank 0 gone: so is this worker
            if (getppid() != parent_) _exit(1);  // it went before the line above
            std::signal(SIGINT, SIG_IGN);        // Ctrl-C is rank 0's to handle
            return;
        }
        children_.push_back(pid);
    }
}

WorkerGroup::~WorkerGroup() {
    if (rank_ > 0) _exit(1);  // a worker unwinding (an exception) must not return into the caller
    if (!finished_) loseWorkers("");
    for (pid_t c : children_) waitpid(c, nullptr, 0);
    if (shared_) {
        for (sem_t& s : shared_->released) sem_destroy(&s);
        munmap(shared_, mappedBytes_);
    }
}

void WorkerGroup::loseWorkers(const std::string& why) {
    for (pid_t c : children_) kill(c, SIGKILL);
    for (pid_t c : children_) waitpid(c, nullptr, 0);
    children_.clear();
    size_ = 1;
    if (!why.empty()) {
        lost_ = why;
        lostAtStep_ = step_;
    }
}

bool WorkerGroup::barrier() {
    if (size_ == 1) return true;
    sem_t* released = &shared_->released[phase_];
    phase_ ^= 1;
    if (shared_->arrived.fetch_add(1) + 1 == size_) {
        shared_->arrived.store(0);  // before the posts: a released rank may arrive at the next barrier at once
        for (int k = 1; k < size_; ++k) sem_post(released);
        return true;
    }
    for (;;) {
        timespec deadline;
        clock_gettime(CLOCK_REALTIME, &deadline);
        deadline.tv_nsec += kLivenessCheckNanoseconds;
        if (deadline.tv_nsec >= 1'000'000'000) deadline.tv_sec += 1, deadline.tv_nsec -= 1'000'000'000;
        if (sem_timedwait(released, &deadline) == 0) return true;
        if (errno == EINTR) continue;
        if (errno != ETIMEDOUT) throw std::system_error(errno, std::generic_category(), "sem_timedwait");
        if (rank_ > 0) {
            if (getppid() != parent_) _exit(1);
            continue;
        }
        for (size_t k = 0; k < children_.size(); ++k) {
            int status = 0;
            if (waitpid(children_[k], &status, WNOHANG) == children_[k]) {
                children_.erase(children_.begin() + long(k));
                loseWorkers(fmt::format("training worker {} {} at step {}", k + 1, describeExit(status), step_));
                return false;
            }
        }
    }
}

StepPlan WorkerGroup::sharePlan(const StepPlan& plan) {
    step_ = plan.step;
    if (size_ == 1) return plan;
    if (rank_ == 0) shared_->plan = plan;
    if (!barrier() || rank_ == 0) return plan;
    return shared_->plan;
}

double WorkerGroup::averageGradients(double loss) {
    if (size_ == 1) return loss;
    const size_t P = parameters_.size();
    uint8_t* mineDefined = defined_ + size_t(rank_) * P;
    float* mine = gradients_ + size_t(rank_) * size_t(floats_);
    for (size_t i = 0; i < P; ++i) {
        const torch::Tensor& g = parameters_[i].grad();
        mineDefined[i] = g.defined();
        if (g.defined()) {
            const torch::Tensor c = g.contiguous();
            std::memcpy(mine + offsets_[i], c.data_ptr<float>(), size_t(c.numel()) * sizeof(float));
        }
    }
    shared_->loss[rank_] = loss;
    if (!barrier()) return loss;  // alone now: this rank's own gradient stands

    // Every rank sums the same slots in the same order, so all get the same bits.
    const float scale = 1.0f / float(size_);
    for (size_t i = 0; i < P; ++i) {
        bool any = false;
        for (int r = 0; r < size_; ++r) any |= defined_[size_t(r) * P + i] != 0;
        if (!any) continue;
        torch::Tensor& p = parameters_[i];
        if (!p.grad().defined() || !p.grad().is_contiguous()) p.mutable_grad() = torch::empty_like(p, torch::MemoryFormat::Contiguous);
        float* out = p.grad().data_ptr<float>();
        const int64_t n = p.numel();
        bool first = true;
        for (int r = 0; r < size_; ++r) {
            if (!defined_[size_t(r) * P + i]) continue;
            const float* g = gradients_ + size_t(r) * size_t(floats_) + offsets_[i];
            if (first) std::memcpy(out, g, size_t(n) * sizeof(float));
            else
                for (int64_t k = 0; k < n; ++k) out[k] += g[k];
            first = false;
        }
        for (int64_t k = 0; k < n; ++k) out[k] *= scale;
    }
    double sum = 0;
    for (int r = 0; r < size_; ++r) {
        if (!std::isfinite(shared_->loss[r])) return NAN;
        sum += shared_->loss[r];
    }
    return sum / size_;
}

bool WorkerGroup::parametersAgree() {
    finished_ = true;
    if (size_ == 1) return true;
    shared_->checksum[rank_] = checksumOf(parameters_);
    if (!barrier()) return true;  // only rank 0 is left
    for (int r = 1; r < size_; ++r)
        if (shared_->checksum[r] != shared_->checksum[0]) return false;
    return true;
}

void WorkerGroup::exitWorker(int code) { _exit(code); }

}  // namespace neumip::train
