#include "render/font.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <set>

namespace flam::render {
namespace {

TEST(FontTest, EveryPrintableCharacterHasItsOwnGlyphAndOthersShowAQuestionMark) {
  std::set<std::array<std::uint8_t, kGlyphCellHeight>> seen;
  for (char c = ' '; c <= '~'; ++c) {
    const auto& glyph = Glyph(c);
    for (std::uint8_t row : glyph)
      EXPECT_LT(row, 1 << (kGlyphCellWidth - 1)) << c;  // column 6 blank
    EXPECT_EQ(glyph[0], 0) << c;                        // row 0 is spacing
    seen.insert(glyph);
  }
  EXPECT_EQ(seen.size(), 95u);
  EXPECT_EQ(Glyph('\x7f'), Glyph('?'));
  EXPECT_EQ(Glyph('\n'), Glyph('?'));
  EXPECT_EQ(Glyph(' '), (std::array<std::uint8_t, kGlyphCellHeight>{}));
}

}  // namespace
}  // namespace flam::render
