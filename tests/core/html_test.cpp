// SPDX-License-Identifier: MIT
#include "core/html.h"

#include <gtest/gtest.h>

namespace auvplan {
namespace {

TEST(HtmlEscape, EscapesEveryMarkupCharacter) {
  EXPECT_EQ(html_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(html_escape("ω1 = 0.5 — ok"), "ω1 = 0.5 — ok");  // UTF-8 passes through
}

TEST(UrlPath, PercentEncodesAllButSafeCharactersAndKeepsSlashes) {
  EXPECT_EQ(url_path("paper-exp1/terrain3d.png"), "paper-exp1/terrain3d.png");
  EXPECT_EQ(url_path("my scenario/a#b.png"), "my%20scenario/a%23b.png");
  EXPECT_EQ(url_path("\"x\""), "%22x%22");
}

}  // namespace
}  // namespace auvplan
