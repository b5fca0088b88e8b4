#pragma once
// Compiles the viewer's next shader program on a worker thread, so no frame waits for it
// (docs/viewer.md, "Background compile"). The worker owns a hidden window whose context shares
// objects with the viewer's, and its own Renderer: for a job it loads the material when asked,
// sets it and draws the job's shot once at a tiny size. That compiles, links and (on llvmpipe,
// whose JIT runs at the first draw) JITs the program, which fills Mesa's on-disk shader cache; the
// viewer's own first draw of the same program then takes both from that cache.
#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <vector>

#include "gl/context.h"
#include "gl/platform_glfw.h"
#include "material/material.h"
#include "render/gpu_material.h"
#include "render/program_key.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace neumip::viewer {

class BackgroundCompiler {
public:
    struct Job {
        Shot shot;                                 // its program is compiled (drawn at a tiny size)
        std::shared_ptr<const Material> material;  // for this material, or
        std::filesystem::path load;                // (when material is null) the one loaded from here
    };
    struct Result {
        int id = 0;                                // what submit() returned
        std::shared_ptr<const Material> material;  // the job's, loaded or given; null when the load failed
        std::filesystem::path load;
        Shot shot;
        std::optional<ProgramKey> key;             // the warmed program, none on failure
        std::string error;                         // why the load or the draw failed
        double loadMs = 0.0, uploadMs = 0.0, compileMs = 0.0, drawMs = 0.0;
    };

    // `platform`: made on the main thread by gl::createGlfwSharedPlatform; the caller's context
    // must be current on the caller again. Destroy on the main thread too (the window ends there).
    BackgroundCompiler(std::unique_ptr<gl::GlfwPlatform> platform, LatentPrecision latents);
    ~BackgroundCompiler();
    BackgroundCompiler(const BackgroundCompiler&) = delete;
    BackgroundCompiler& operator=(const BackgroundCompiler&) = delete;

    // Queues a job, replacing one not yet started; returns its id.
    int submit(Job job);
    // A finished job, once each.
    std::optional<Result> poll();
    // A job is queued or running.
    bool busy() const;
    // The worker could not start its context (then every job fails with it); empty when it runs.
    std::string startError() const;

private:
    void run(std::unique_ptr<gl::GlfwPlatform> platform);
    Result work(Renderer& renderer, const Job& job, int id);

    LatentPrecision latents_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<std::pair<int, Job>> queued_;
    std::vector<Result> done_;
    bool running_ = false, stop_ = false;
    int nextId_ = 1;
    std::string startError_;
    std::shared_ptr<const Material> held_;  // the worker renderer's material (worker thread only)
    std::unique_ptr<gl::Context> context_;  // made on the worker, destroyed on the main thread (its window)
    std::thread thread_;
};

}  // namespace neumip::viewer
