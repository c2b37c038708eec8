// The exercises' table holds together: each row's name is its own, its starters are embedded,
// the slips it names are in the slips' table (and each slip is some row's), a Maps row binds a
// diffuse and a specular map, and the names read back to their rows.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "exercise/exercise.h"
#include "exercise/slips.h"
#include "exercise/starters.h"

namespace phonglab {
namespace {

TEST(ExerciseTable, EachRowIsWholeAndNamedOnce) {
    std::set<std::string_view> names;
    ASSERT_GE(exerciseRows().size(), 10u);
    for (std::size_t i = 0; i < exerciseRows().size(); ++i) {
        const Exercise e(i);
        SCOPED_TRACE(e.name());
        EXPECT_TRUE(names.insert(e->name).second) << "named twice";
        EXPECT_FALSE(e->meaning.empty());
        EXPECT_FALSE(e->task.empty());
        ASSERT_EQ(exerciseNamed(e->name), e);
        // The starters are embedded and are the chapter's interface.
        const ExerciseStarter s = exerciseStarter(e);
        EXPECT_NE(s.vertex.find("aPos"), std::string_view::npos);
        EXPECT_NE(s.fragment.find("FragColor"), std::string_view::npos);
        const std::string readme = starterReadme(e, "a.vert", "a.frag");
        EXPECT_NE(readme.find(std::string(e->task)), std::string::npos);
        EXPECT_NE(readme.find("phonglab check " + e.name() + " --vertex a.vert"),
                  std::string::npos);
        if (e->traits.usesMaps()) {
            EXPECT_FALSE(e->maps.diffuse.empty());
            EXPECT_FALSE(e->maps.specular.empty());
        } else {
            EXPECT_TRUE(e->maps.diffuse.empty() && e->maps.specular.empty());
        }
        // The Basic Lighting exercises' mistakes are the catalogue's; of them only exercise 3
        // has a slip of its own (the light left in world space, tried at the found and the
        // declared constants).
        if (!e->traits.setsUniforms() && e->name != "view-space") {
            EXPECT_TRUE(e->slips[0].empty()) << e->name;
        }
    }
    EXPECT_EQ(exerciseNamed("no-such-exercise"), std::nullopt);
    EXPECT_THROW(exercise("no-such-exercise"), std::logic_error);
}

TEST(ExerciseTable, EverySlipNamedIsInTheSlipsTableAndEachIsTried) {
    std::set<std::string_view> tried;
    for (const ExerciseRow& r : exerciseRows()) {
        bool ended = false;
        for (const std::string_view name : r.slips) {
            if (name.empty()) {
                ended = true;
                continue;
            }
            EXPECT_FALSE(ended) << r.name << ": " << name << " after an empty entry is never tried";
            EXPECT_NE(slipNamed(name), nullptr) << r.name << " names the slip " << name;
            tried.insert(name);
        }
    }
    for (const Slip& s : slips()) {
        EXPECT_TRUE(tried.count(s.name)) << s.name << " is no exercise's";
        EXPECT_NE(s.apply, nullptr);
    }
}

TEST(ExerciseTable, GouraudsPerFragmentTwinIsTheSpecularExercise) {
    ExerciseTraits t = exercise("gouraud")->traits;
    ASSERT_EQ(t.evaluate, Evaluate::Vertex);
    t.evaluate = Evaluate::Fragment;
    ASSERT_TRUE(exerciseWith(t));
    EXPECT_EQ(exerciseWith(t)->name(), "specular");
}

}  // namespace
}  // namespace phonglab
