// Image files: the PNG holds the EXR's colours (straight alpha, 8 bits) pixel by pixel; a
// full disk leaves no PNG behind; a header that claims more pixels than its file holds is
// refused before the pixels are allocated; compositing over a background makes it opaque.
#include "image.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "error.h"

namespace umvr {
namespace {

namespace fs = std::filesystem;

class ImageFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("umvr_image_" + std::to_string(::getpid()) + "_" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& n) const { return (dir_ / n).string(); }
  fs::path dir_;
};

// Premultiplied colours of every kind: opaque, half and faint alpha, transparent.
Image gradient(int w, int h) {
  Image img(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const float a = float(j) / float(h - 1);
      const float r = 0.2f + 0.7f * float(i) / float(w), g = 0.42f, b = 0.85f;
      img.set(i, j, {r * a, g * a, b * a, a});
    }
  return img;
}

TEST_F(ImageFiles, PngHoldsTheExrColoursPixelByPixel) {
  const Image img = gradient(23, 17);
  img.write(path("a.exr"));
  img.write(path("a.png"));
  const Image exr = Image::read(path("a.exr"));
  // The PNG's own bytes, as straight alpha (without OpenImageIO associating them on reading).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path("a.png"), &config);
  ASSERT_TRUE(in);
  ASSERT_EQ(in->spec().nchannels, 4);
  std::vector<unsigned char> png(std::size_t(23) * 17 * 4);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, png.data()));
  int off = 0;
  for (int j = 0; j < 17; ++j)
    for (int i = 0; i < 23; ++i) {
      const float* p = exr.pixel(i, j);
      const unsigned char* q = &png[(std::size_t(j) * 23 + i) * 4];
      const int alpha = int(std::lround(p[3] * 255));
      bool bad = std::abs(int(q[3]) - alpha) > 0;
      if (alpha > 0)
        for (int c = 0; c < 3; ++c) bad |= std::abs(int(q[c]) - int(std::lround(p[c] / p[3] * 255))) > 0;
      off += bad;
    }
  EXPECT_EQ(off, 0) << "PNG pixels differing from the EXR's straight colours";
}

TEST_F(ImageFiles, CompositeOverABackgroundIsOpaque) {
  Image img = gradient(4, 3);
  img.compositeOver(1, 0.5, 0);
  const float* clear = img.pixel(0, 0);  // alpha 0: the background itself
  EXPECT_FLOAT_EQ(clear[0], 1.0f);
  EXPECT_FLOAT_EQ(clear[1], 0.5f);
  EXPECT_FLOAT_EQ(clear[2], 0.0f);
  const float* half = img.pixel(1, 1);  // alpha 0.5: half the colour, half the background
  EXPECT_NEAR(half[1], 0.42f * 0.5f + 0.5f * 0.5f, 1e-6);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) EXPECT_EQ(img.pixel(i, j)[3], 1.0f);
}

TEST_F(ImageFiles, FullDiskLeavesNoPng) {
  const Image img = gradient(64, 64);
  const std::string target = path("full.png");
  const pid_t pid = fork();
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG, as it would with ENOSPC
    const rlimit rl{200, 200};
    setrlimit(RLIMIT_FSIZE, &rl);
    try {
      img.write(target);
    } catch (const InputError& e) {
      _exit(std::string(e.what()).find("File too large") != std::string::npos ? 0 : 2);
    }
    _exit(1);  // written without an error
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: the full disk went unnoticed; 2: the message lacks the reason";
  EXPECT_TRUE(fs::is_empty(dir_)) << "a partial PNG or its temporary was left";
}

TEST_F(ImageFiles, HeaderClaimingMorePixelsThanTheFileIsRefused) {
  std::ofstream(path("big.pfm"), std::ios::binary) << "PF\n8000 8000\n-1.0\n" << std::string(1200, '\0');
  try {
    Image::read(path("big.pfm"));
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("big.pfm: truncated: a 8000x8000 PFM needs 768000000 bytes"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace umvr
