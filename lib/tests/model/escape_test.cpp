#include <catch2/catch.hpp>

#include "dynlab/util/escape.hpp"

using dynlab::escape_markup;

TEST_CASE("escape_markup replaces the five markup special characters", "[escape]") {
  CHECK(escape_markup("a < b & c > \"d\"") == "a &lt; b &amp; c &gt; &quot;d&quot;");
  CHECK(escape_markup("it's") == "it&apos;s");
  CHECK(escape_markup("<script>alert(1)</script>") == "&lt;script&gt;alert(1)&lt;/script&gt;");
  CHECK(escape_markup("&amp;") == "&amp;amp;");  // escaped text is escaped again, never passed through
}

TEST_CASE("escape_markup leaves other text, UTF-8 included, as it is", "[escape]") {
  CHECK(escape_markup("τ₂ [N·m]") == "τ₂ [N·m]");
  CHECK(escape_markup("") == "");
}
