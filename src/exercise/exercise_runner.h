// The lab's Exercise section at work: the learner's program drawn on the exercise's battery in
// the lab's context, then graded against the reference on a thread of its own, so that the
// window keeps drawing while a check runs (a failing one takes a second or two).
#pragma once

#include <future>
#include <optional>
#include <string>
#include <vector>

#include "exercise/grade.h"
#include "render/learner_program.h"
#include "render/scene_renderer.h"

namespace phonglab {

class ExerciseRunner {
  public:
    ExerciseRunner() = default;
    ~ExerciseRunner();  // waits for a grading under way
    ExerciseRunner(const ExerciseRunner&) = delete;
    ExerciseRunner& operator=(const ExerciseRunner&) = delete;

    // Draws the battery of `e` with `program` now (a current GL context), and grades it in the
    // background. A check asked for while one runs starts when that one is done, with the
    // program as it is then (asked again through `start`).
    void start(Exercise e, SceneRenderer& renderer, const LearnerProgram& program);
    // Takes a finished grading; true when one finished since the last call.
    bool poll();
    bool running() const { return pending_.valid(); }

    Exercise exercise() const { return exercise_; }
    const std::optional<CheckReport>& report() const { return report_; }
    const std::vector<BatteryScene>& battery() const { return battery_; }
    const std::vector<Image>& yours() const { return yours_; }
    int finished() const { return finished_; }  // gradings done so far
    std::string error() const { return error_; }

  private:
    Exercise exercise_;
    std::vector<BatteryScene> battery_;
    std::vector<Image> yours_;
    std::future<CheckReport> pending_;
    std::optional<CheckReport> report_;
    int finished_ = 0;
    std::string error_;
};

}  // namespace phonglab
