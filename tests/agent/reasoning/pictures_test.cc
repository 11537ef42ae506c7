#include "agent/reasoning/pictures.h"

#include <opencv2/imgcodecs.hpp>
#include <gtest/gtest.h>

#include "core/palette.h"

namespace zsn::agent::reasoning {
namespace {

// 10 x 10 cells of 0.2 m from (0, 0): the left half an observed bathroom,
// the right half a predicted bedroom, one obstacle cell.
RoomTypeMap TwoRooms() {
  RoomTypeMap m;
  m.rows = m.cols = 10;
  m.cell = 0.2;
  m.type.assign(m.size(), -1);
  m.observed.assign(m.size(), 0);
  m.predicted.assign(m.size(), 0);
  m.confidence.assign(m.size(), 1.0f);
  m.object.assign(m.size(), -1);
  m.obstacle.assign(m.size(), 0);
  for (int r = 0; r < 10; ++r) {
    for (int c = 0; c < 10; ++c) {
      const size_t i = static_cast<size_t>(r) * 10 + c;
      m.type[i] = static_cast<int8_t>(c < 5 ? api::RoomType::kBathroom : api::RoomType::kBedroom);
      m.observed[i] = c < 5;
      m.predicted[i] = c >= 5;
    }
  }
  m.obstacle[0] = 1;  // cell (row 0, col 0): the bottom-left corner of the picture
  return m;
}

cv::Vec3b At(const cv::Mat& img, int x, int y) { return img.at<cv::Vec3b>(y, x); }
cv::Vec3b Bgr(const cv::Scalar& s) { return cv::Vec3b(cvRound(s[0]), cvRound(s[1]), cvRound(s[2])); }

TEST(Pictures, TheEamPictureColoursRoomsMarksFrontiersAndHasALegend) {
  PictureOptions o;
  o.pixels_per_cell = 10;
  o.margin_cells = 0;
  Candidate f;
  f.id = 3;
  f.position = {1.5, 1.0};  // in the bedroom half
  api::Pose robot;
  robot.x = 0.5, robot.y = 1.5, robot.yaw = 0.0;
  const cv::Mat img = PaintEamPicture(TwoRooms(), {f}, robot, o);
  ASSERT_EQ(img.rows, 100);
  EXPECT_GT(img.cols, 100);  // the legend on the right
  // Picture row 0 is the highest y. Cell (row 9, col 1): observed bathroom.
  EXPECT_EQ(At(img, 15, 5), Bgr(api::RoomTypeColour(static_cast<int>(api::RoomType::kBathroom))));
  // Cell (row 9, col 8): predicted bedroom, paler: half the colour plus 40.
  const cv::Scalar bed = api::RoomTypeColour(static_cast<int>(api::RoomType::kBedroom));
  EXPECT_EQ(At(img, 85, 5), Bgr(0.5 * bed + cv::Scalar(40, 40, 40)));
  // The obstacle cell (row 0, col 0) is dark grey.
  EXPECT_EQ(At(img, 5, 95), cv::Vec3b(60, 60, 60));
  // The frontier's yellow disc at (1.5, 1.0) -> pixel (75, 50), off its digit.
  EXPECT_EQ(At(img, 75, 43), cv::Vec3b(0, 230, 255));
  // The robot's white disc at (0.5, 1.5) -> pixel (25, 25).
  EXPECT_EQ(At(img, 24, 27), cv::Vec3b(255, 255, 255));
}

TEST(Pictures, PngBytesDecodeToThePictureAndAreDeterministic) {
  Candidate k;
  k.id = 1;
  k.position = {0.5, 0.5};
  k.objects = {api::ObjectCategory::kSink};
  api::Pose robot;
  const cv::Mat img = PaintObjectPicture(TwoRooms(), {k}, robot);
  const std::vector<unsigned char> png = EncodePng(img);
  EXPECT_EQ(png, EncodePng(PaintObjectPicture(TwoRooms(), {k}, robot)));
  const cv::Mat back = cv::imdecode(png, cv::IMREAD_COLOR);
  ASSERT_EQ(back.size(), img.size());
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace zsn::agent::reasoning
