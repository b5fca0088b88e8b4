#include "viewer/background_compiler.h"

#include <chrono>

#include <GLFW/glfw3.h>

namespace neumip::viewer {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

}  // namespace

BackgroundCompiler::BackgroundCompiler(std::unique_ptr<gl::GlfwPlatform> platform, LatentPrecision latents)
    : latents_(latents) {
    thread_ = std::thread([this, p = std::move(platform)]() mutable { run(std::move(p)); });
}

BackgroundCompiler::~BackgroundCompiler() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
    context_.reset();  // here, on the main thread: GLFW destroys windows only there
}

int BackgroundCompiler::submit(Job job) {
    int id = 0;
    {
        std::lock_guard lock(mutex_);
        id = nextId_++;
        queued_.emplace(id, std::move(job));
    }
    wake_.notify_all();
    return id;
}

std::optional<BackgroundCompiler::Result> BackgroundCompiler::poll() {
    std::lock_guard lock(mutex_);
    if (done_.empty()) return std::nullopt;
    Result r = std::move(done_.front());
    done_.erase(done_.begin());
    return r;
}

bool BackgroundCompiler::busy() const {
    std::lock_guard lock(mutex_);
    return running_ || queued_.has_value();
}

std::string BackgroundCompiler::startError() const {
    std::lock_guard lock(mutex_);
    return startError_;
}

void BackgroundCompiler::run(std::unique_ptr<gl::GlfwPlatform> platform) {
    std::optional<Renderer> renderer;
    try {
        platform->makeCurrent();
        context_ = std::make_unique<gl::Context>(std::move(platform));
        renderer.emplace(*context_);
    } catch (const std::exception& e) {
        std::lock_guard lock(mutex_);
        startError_ = e.what();
    }
    for (;;) {
        std::pair<int, Job> job;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || queued_.has_value(); });
            if (stop_) break;
            job = std::move(*queued_);
            queued_.reset();
            running_ = true;
        }
        Result r;
        if (renderer) {
            r = work(*renderer, job.second, job.first);
        } else {
            r.id = job.first;
            r.error = startError();
        }
        std::lock_guard lock(mutex_);
        done_.push_back(std::move(r));
        running_ = false;
    }
    renderer.reset();  // its GL objects go while its context is current
    glfwMakeContextCurrent(nullptr);
}

BackgroundCompiler::Result BackgroundCompiler::work(Renderer& renderer, const Job& job, int id) {
    Result r;
    r.id = id;
    r.load = job.load;
    r.shot = job.shot;
    r.material = job.material;
    try {
        if (!r.material) {
            const auto start = Clock::now();
            r.material = std::make_shared<const Material>(loadMaterial(job.load));
            r.loadMs = msSince(start);
        }
        if (r.material != held_) {
            const auto start = Clock::now();
            renderer.setMaterial(*r.material, latents_);
            held_ = r.material;
            r.uploadMs = msSince(start);
        }
        // A few pixels compile the same code as the full size, with one catch: llvmpipe's shader
        // variant key holds whether each sampled texture's sides are powers of two, and the
        // material pass samples the surface pass's targets, which have the shot's size. So the
        // tiny size keeps that property of the shot's (else the viewer's draw JITs again).
        auto tinySide = [](int n) { return n > 0 && (n & (n - 1)) == 0 ? 32 : 33; };
        Shot tiny = job.shot;
        tiny.width = tinySide(job.shot.width);
        tiny.height = tinySide(job.shot.height);
        renderer.draw(tiny);
        const Renderer::DrawTimes& t = renderer.lastDraw();
        r.compileMs = t.sourceMs + t.compileMs;
        r.drawMs = t.drawMs;
        r.key = renderer.programKey(tiny);
    } catch (const std::exception& e) {
        r.error = e.what();
    }
    return r;
}

}  // namespace neumip::viewer
