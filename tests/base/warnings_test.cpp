// Warnings: worded as errors are, printed on stderr, passed to the listener of the moment
// (nested listeners restore the one before), about the face of the scope they are said in.
#include "base/warnings.h"
#include <gtest/gtest.h>
#include <thread>
#include <vector>

namespace kao {
namespace {

TEST(Warnings, AreWordedAsErrorsArePrintedAndPassedToTheListener) {
    std::vector<Warning> outer, inner;
    {
        const WarningListener a([&](const Warning& w) { outer.push_back(w); });
        ::testing::internal::CaptureStderr();
        warn({"shot.json", "/faces/0", "doubtful"});
        {
            const WarningListener b([&](const Warning& w) { inner.push_back(w); });
            warn({"", "", "inner only"});
        }
        std::thread([] { warn({"x.json", "", "from a worker"}); }).join();
        const std::string err = ::testing::internal::GetCapturedStderr();
        EXPECT_EQ(err, "kao: warning: shot.json: /faces/0: doubtful\nkao: warning: inner only\nkao: warning: x.json: from a worker\n");
    }
    warn({"", "", "nobody listens"});
    ASSERT_EQ(outer.size(), 2u);
    EXPECT_EQ(outer[0].text(), "shot.json: /faces/0: doubtful");
    EXPECT_EQ(outer[1].file, "x.json");
    ASSERT_EQ(inner.size(), 1u);
    EXPECT_EQ(inner[0].message, "inner only");
}

TEST(Warnings, TakeTheFaceOfTheirScopeUnlessTheyNameOne) {
    std::vector<Warning> got;
    const WarningListener listen([&](const Warning& w) { got.push_back(w); });
    {
        const WarningFaceScope about("lee");
        warn({"a.json", "", "one"});
        warn({"b.json", "", "two", "kim"});
        std::thread([] { warn({"c.json", "", "another thread's"}); }).join();
    }
    warn({"d.json", "", "after"});
    ASSERT_EQ(got.size(), 4u);
    EXPECT_EQ(got[0].face, "lee");
    EXPECT_EQ(got[1].face, "kim");
    EXPECT_EQ(got[2].face, "");
    EXPECT_EQ(got[3].face, "");
}

}  // namespace
}  // namespace kao
