#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
int main(int c, char** v){ cv::Mat m = cv::imread(v[1]); std::string op = v[2]; cv::Mat o;
 if (op == "flip") cv::flip(m, o, 1);
 else { double ang = std::stod(op); cv::Mat r = cv::getRotationMatrix2D(cv::Point2f(m.cols/2.f, m.rows/2.f), ang, 1.0); cv::warpAffine(m, o, r, m.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE); }
 cv::imwrite(v[3], o); }
