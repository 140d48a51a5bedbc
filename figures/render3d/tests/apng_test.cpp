// The APNG writer and reader: frames read back equal the frames written (opaque and translucent,
// moved, unchanged), delays keep their times, a frame stores only what changed, and damaged or
// misused files are refused by name. Synthetic images: no renderer needed, well under a second.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "dynlab/render3d/apng.hpp"

using namespace dynlab::render3d;

namespace {

/// A w x h image: a vertical grey gradient with an opaque square of side 6 at (x, y) in `colour`.
Image square_at(int w, int h, int x, int y, std::uint8_t colour, std::uint8_t alpha = 255) {
  std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h * 4);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const bool in = c >= x && c < x + 6 && r >= y && r < y + 6;
      std::uint8_t* p = &px[(static_cast<std::size_t>(r) * w + c) * 4];
      p[0] = in ? colour : static_cast<std::uint8_t>(255 - r);
      p[1] = in ? 40 : static_cast<std::uint8_t>(255 - r);
      p[2] = in ? 200 : static_cast<std::uint8_t>(250 - r);
      p[3] = in ? alpha : 255;
    }
  return Image(w, h, std::move(px), Camera{});
}

std::vector<unsigned char> encode(const std::vector<Image>& frames, const std::vector<double>& delays) {
  ApngWriter apng(frames[0].width(), frames[0].height(), static_cast<int>(frames.size()));
  for (std::size_t i = 0; i < frames.size(); ++i) apng.add(frames[i], delays[i]);
  return apng.finish();
}

}  // namespace

TEST_CASE("APNG frames read back as written, with their delays", "[apng]") {
  std::vector<Image> frames;
  std::vector<double> delays;
  for (int i = 0; i < 5; ++i) {
    frames.push_back(square_at(40, 30, 3 + 5 * i, 4 + 3 * i, static_cast<std::uint8_t>(50 * i)));
    delays.push_back(0.04 + 0.01 * i);
  }
  frames.push_back(frames.back());  // an unchanged frame: a held pose
  delays.push_back(1.0);
  const Apng back = read_apng(encode(frames, delays));
  CHECK(back.width == 40);
  CHECK(back.height == 30);
  CHECK(back.plays == 0);
  CHECK(back.default_image_is_first);
  REQUIRE(back.frames.size() == frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    INFO("frame " << i);
    CHECK(back.frames[i].image.rgba() == frames[i].rgba());
    // frame_delay's bound: the finest denominator, within half a step of it.
    CHECK(std::abs(back.frames[i].delay.seconds() - delays[i]) <= 0.5 / back.frames[i].delay.den);
  }
  // Frame 1 stores the rectangle around both squares, not the canvas.
  CHECK(back.frames[1].width == 11);
  CHECK(back.frames[1].height == 9);
  CHECK(back.frames[5].width * back.frames[5].height == 1);
}

TEST_CASE("APNG keeps translucent pixels exact (blend source, not over)", "[apng]") {
  const std::vector<Image> frames{square_at(20, 20, 2, 2, 10, 128), square_at(20, 20, 9, 9, 200, 60)};
  const Apng back = read_apng(encode(frames, {0.5, 0.5}));
  REQUIRE(back.frames.size() == 2);
  CHECK(back.frames[0].image.rgba() == frames[0].rgba());
  CHECK(back.frames[1].image.rgba() == frames[1].rgba());
}

TEST_CASE("frame_delay picks the finest denominator and refuses what APNG cannot hold", "[apng]") {
  CHECK(frame_delay(0.04).num == 400);
  CHECK(frame_delay(0.04).den == 10000);
  CHECK(frame_delay(100).den == 100);
  CHECK(frame_delay(100).num == 10000);
  for (const double bad : {0.0, -1.0, 1e-6, 1e9, 1.0 / 0.0, 0.0 / 0.0}) CHECK_THROWS_AS(frame_delay(bad), ApngError);
}

TEST_CASE("the writer refuses frames of another size, too many frames and too few", "[apng]") {
  ApngWriter apng(10, 10, 1);
  CHECK_THROWS_AS(apng.add(square_at(12, 10, 0, 0, 1), 0.1), ApngError);
  CHECK_THROWS_AS(apng.finish(), ApngError);
  apng.add(square_at(10, 10, 0, 0, 1), 0.1);
  CHECK_THROWS_AS(apng.add(square_at(10, 10, 0, 0, 1), 0.1), ApngError);
  CHECK_NOTHROW(apng.finish());
  CHECK_THROWS_AS(ApngWriter(0, 10, 1), ApngError);
}

TEST_CASE("a damaged APNG is refused, naming the chunk", "[apng]") {
  const std::vector<unsigned char> good =
      encode({square_at(16, 16, 1, 1, 9), square_at(16, 16, 5, 5, 90)}, {0.1, 0.1});
  std::vector<unsigned char> flipped = good;
  flipped[40] ^= 0x01;  // inside IHDR or acTL: its CRC no longer matches
  CHECK_THROWS_WITH(read_apng(flipped), Catch::Contains("bad CRC"));
  const std::vector<unsigned char> cut(good.begin(), good.begin() + static_cast<long>(good.size() / 2));
  CHECK_THROWS_AS(read_apng(cut), ApngError);
  CHECK_THROWS_WITH(read_apng({1, 2, 3}), Catch::Contains("signature"));
}
