// The battery drawn on the main thread (GL), the grading (CPU only) on a worker.
#include "exercise/exercise_runner.h"

#include <chrono>

#include "exercise/battery_images.h"

namespace phonglab {

ExerciseRunner::~ExerciseRunner() {
    if (pending_.valid()) pending_.wait();
}

void ExerciseRunner::start(Exercise e, SceneRenderer& renderer, const LearnerProgram& program) {
    if (pending_.valid()) pending_.wait();  // one at a time; the newest program wins
    exercise_ = e;
    battery_ = exerciseBattery(e);
    try {
        yours_ = drawBattery(renderer, program, battery_);
    } catch (const std::exception& ex) {
        error_ = ex.what();
        return;
    }
    error_.clear();
    pending_ = std::async(std::launch::async,
                          [e, battery = battery_, yours = yours_,
                           source = LearnerSource{program.vertexText(), program.fragmentText()}] {
                              return gradeExercise(e, battery, yours, std::nullopt, source);
                          });
}

bool ExerciseRunner::poll() {
    if (!pending_.valid() ||
        pending_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
        return false;
    }
    try {
        report_ = pending_.get();
    } catch (const std::exception& ex) {
        error_ = ex.what();
        report_.reset();
    }
    ++finished_;
    return true;
}

}  // namespace phonglab
