// Shell words: each one, given to a real bash, reads back as the bytes it was made from.
#include "util/shell_word.h"

#include <string>

#include <gtest/gtest.h>

#include "support/run_process.h"

namespace phonglab {
namespace {

TEST(ShellWord, PlainWordsStayAsTheyAre) {
    for (const char* w : {"cell.png", "--light-pos", "1,-2.5,3", "a/b_c@d%e+f=g:h"}) {
        EXPECT_EQ(shellWord(w), w);
    }
}

TEST(ShellWord, EveryWordReadsBackThroughBash) {
    for (const std::string& w :
         {std::string("my model.obj"), std::string("it's.obj"), std::string("a;b|c&d"),
          std::string("$HOME`x`"), std::string("caf\xC3\xA9.obj"), std::string("m\xFF.obj"),
          std::string("tab\there"), std::string("back\\slash'quote\xFE"), std::string()}) {
        const std::string quoted = shellWord(w);
        // A name with the byte FF had been printed with U+FFFD, which names another file.
        EXPECT_EQ(quoted.find("\xEF\xBF\xBD"), std::string::npos) << quoted;
        const auto r = test::runProcess("/bin/bash", {"-c", "printf %s " + quoted});
        ASSERT_EQ(r.exitCode, 0) << quoted << ": " << r.err;
        EXPECT_EQ(r.out, w) << quoted;
    }
}

}  // namespace
}  // namespace phonglab
