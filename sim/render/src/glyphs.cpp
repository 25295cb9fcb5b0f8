#include "glyphs.h"

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "poplar/draw/cv_image.h"
#include "poplar/draw/primitives.h"

namespace poplar::render {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegrees = 180.0 / kPi;

/// A regular star or polygon: `points` outer vertices at radius r, alternating with inner ones at r * inner
/// (inner = 1 for a plain polygon), the first vertex at angle `start` (radians, pixel frame).
std::vector<cv::Point> starPoints(double x, double y, double r, int points, double inner, double start) {
    std::vector<cv::Point> out;
    const int n = inner == 1.0 ? points : 2 * points;
    for (int i = 0; i < n; ++i) {
        const double a = start + 2 * kPi * i / n;
        const double radius = (inner != 1.0 && i % 2 == 1) ? r * inner : r;
        out.push_back(draw::subpixel(x + radius * std::cos(a), y + radius * std::sin(a)));
    }
    return out;
}

cv::Size subpixelAxes(double a, double b) {
    return {cvRound(a * (1 << draw::kShift)), cvRound(b * (1 << draw::kShift))};
}

void ellipse(cv::Mat& image, double x, double y, double a, double b, double angle, draw::Rgb colour,
             int thickness = -1) {
    cv::ellipse(image, draw::subpixel(x, y), subpixelAxes(a, b), angle * kDegrees, 0, 360, draw::bgr(colour), thickness,
                cv::LINE_AA, draw::kShift);
}

}  // namespace

void Glyphs::flower(std::size_t kind, double x, double y, double r) {
    const draw::Rgb fill = s_.flowerColour(kind);
    const draw::Rgb outline = draw::shade(fill, 0.55);
    const int line = std::max(1, cvRound(r / 10));
    const double up = -kPi / 2;
    switch (Style::flowerShape(kind)) {
        case FlowerShape::Blossom: {
            // Five round petals around a round heart: outlines first, then the fills over them.
            for (int pass = 0; pass < 2; ++pass) {
                const double grow = pass == 0 ? line : 0;
                const draw::Rgb c = pass == 0 ? outline : fill;
                for (int i = 0; i < 5; ++i) {
                    const double a = up + 2 * kPi * i / 5;
                    draw::disc(image_, x + 0.52 * r * std::cos(a), y + 0.52 * r * std::sin(a), 0.46 * r + grow, c);
                }
                draw::disc(image_, x, y, 0.5 * r + grow, c);
            }
            break;
        }
        case FlowerShape::Star:
            draw::fillPolygon(image_, starPoints(x, y, r, 5, 0.45, up), fill, outline, line);
            break;
        case FlowerShape::Diamond:
            draw::fillPolygon(image_,
                              {draw::subpixel(x, y - r), draw::subpixel(x + 0.72 * r, y), draw::subpixel(x, y + r),
                               draw::subpixel(x - 0.72 * r, y)},
                              fill, outline, line);
            break;
        case FlowerShape::Triangle:
            draw::fillPolygon(image_, starPoints(x, y + 0.12 * r, r, 3, 1.0, up), fill, outline, line);
            break;
        case FlowerShape::Square:
            draw::fillPolygon(image_, starPoints(x, y, r, 4, 1.0, kPi / 4), fill, outline, line);
            break;
        case FlowerShape::Hexagon:
            draw::fillPolygon(image_, starPoints(x, y, r, 6, 1.0, 0), fill, outline, line);
            break;
    }
}

void Glyphs::soil(double x, double y, double r, draw::Rgb colour) { draw::disc(image_, x, y, r, colour); }

void Glyphs::shadow(double x, double y, double rx, double ry, double angle) {
    const cv::Rect area(cvFloor(x - rx - ry - 2), cvFloor(y - rx - ry - 2), cvCeil(2 * (rx + ry) + 4),
                        cvCeil(2 * (rx + ry) + 4));
    draw::blended(image_, area, 0.22, [&](cv::Mat& layer, cv::Point2d o) {
        ellipse(layer, x - o.x, y - o.y, rx, ry, angle, {20, 30, 20});
    });
}

void Glyphs::bee(double x, double y, double r, double heading) {
    const double fx = std::cos(heading), fy = std::sin(heading);  // forward
    const double sx = -fy, sy = fx;                               // to the bee's right
    const double a = 1.2 * r, b = 0.82 * r;                       // body semi-axes
    shadow(x + 0.25 * r, y + 0.35 * r, a, b, heading);
    // Translucent wings, swept back a little.
    const cv::Rect wings(cvFloor(x - 2 * r), cvFloor(y - 2 * r), cvCeil(4 * r) + 1, cvCeil(4 * r) + 1);
    draw::blended(image_, wings, 0.78, [&](cv::Mat& layer, cv::Point2d o) {
        for (int side : {-1, 1}) {
            const double wx = x - o.x - 0.25 * r * fx + side * 0.85 * r * sx;
            const double wy = y - o.y - 0.25 * r * fy + side * 0.85 * r * sy;
            const double angle = heading + side * kPi / 2 - side * 0.35;
            ellipse(layer, wx, wy, 0.8 * r, 0.45 * r, angle, s_.wing);
            ellipse(layer, wx, wy, 0.8 * r, 0.45 * r, angle, draw::shade(s_.wing, 0.65), std::max(1, cvRound(r / 12)));
        }
    });
    // Stinger, body, stripes, head.
    draw::fillPolygon(image_,
                      {draw::subpixel(x - 0.95 * a * fx + 0.2 * r * sx, y - 0.95 * a * fy + 0.2 * r * sy),
                       draw::subpixel(x - 0.95 * a * fx - 0.2 * r * sx, y - 0.95 * a * fy - 0.2 * r * sy),
                       draw::subpixel(x - 1.3 * a * fx, y - 1.3 * a * fy)},
                      s_.beeStripe, s_.beeStripe, 0);
    ellipse(image_, x, y, a, b, heading, s_.bee);
    const int stripe = std::max(2, cvRound(0.24 * r));
    for (double t : {-0.55, 0.3}) {
        const double half = 0.9 * b * std::sqrt(1 - t * t);
        const double cx = x + t * a * fx, cy = y + t * a * fy;
        cv::line(image_, draw::subpixel(cx - half * sx, cy - half * sy), draw::subpixel(cx + half * sx, cy + half * sy),
                 draw::bgr(s_.beeStripe), stripe, cv::LINE_AA, draw::kShift);
    }
    ellipse(image_, x, y, a, b, heading, draw::shade(s_.bee, 0.6), std::max(1, cvRound(r / 14)));
    draw::disc(image_, x + 1.02 * a * fx, y + 1.02 * a * fy, 0.42 * r, s_.beeStripe);
}

void Glyphs::bird(double x, double y, double r, double heading) {
    const double fx = std::cos(heading), fy = std::sin(heading);
    const double sx = -fy, sy = fx;
    shadow(x + 0.22 * r, y + 0.32 * r, 0.95 * r, 0.9 * r, heading);
    const draw::Rgb wing = draw::shade(s_.bird, 0.78);
    // Tail, wings, body, head, beak, eyes.
    draw::fillPolygon(image_,
                      {draw::subpixel(x - 0.6 * r * fx + 0.32 * r * sx, y - 0.6 * r * fy + 0.32 * r * sy),
                       draw::subpixel(x - 0.6 * r * fx - 0.32 * r * sx, y - 0.6 * r * fy - 0.32 * r * sy),
                       draw::subpixel(x - 1.2 * r * fx - 0.22 * r * sx, y - 1.2 * r * fy - 0.22 * r * sy),
                       draw::subpixel(x - 1.2 * r * fx + 0.22 * r * sx, y - 1.2 * r * fy + 0.22 * r * sy)},
                      wing, wing, 0);
    for (int side : {-1, 1})
        ellipse(image_, x - 0.1 * r * fx + side * 0.55 * r * sx, y - 0.1 * r * fy + side * 0.55 * r * sy, 0.95 * r,
                0.32 * r, heading + side * 1.15, wing);
    ellipse(image_, x, y, 0.78 * r, 0.5 * r, heading, s_.bird);
    const double hx = x + 0.62 * r * fx, hy = y + 0.62 * r * fy;
    draw::fillPolygon(image_,
                      {draw::subpixel(hx + 0.25 * r * fx + 0.13 * r * sx, hy + 0.25 * r * fy + 0.13 * r * sy),
                       draw::subpixel(hx + 0.25 * r * fx - 0.13 * r * sx, hy + 0.25 * r * fy - 0.13 * r * sy),
                       draw::subpixel(hx + 0.62 * r * fx, hy + 0.62 * r * fy)},
                      s_.beak, draw::shade(s_.beak, 0.7), 1);
    draw::disc(image_, hx, hy, 0.34 * r, draw::shade(s_.bird, 1.2));
    for (int side : {-1, 1}) {
        const double ex = hx + 0.12 * r * fx + side * 0.17 * r * sx, ey = hy + 0.12 * r * fy + side * 0.17 * r * sy;
        draw::disc(image_, ex, ey, 0.09 * r, {255, 255, 255});
        draw::disc(image_, ex + 0.03 * r * fx, ey + 0.03 * r * fy, 0.045 * r, {10, 10, 10});
    }
}

void Glyphs::sun(double x, double y, double r) {
    const draw::Rgb colour{244, 180, 30};
    for (int i = 0; i < 8; ++i) {
        const double a = 2 * kPi * i / 8;
        cv::line(image_, draw::subpixel(x + 1.35 * r * std::cos(a), y + 1.35 * r * std::sin(a)),
                 draw::subpixel(x + 1.8 * r * std::cos(a), y + 1.8 * r * std::sin(a)), draw::bgr(colour),
                 std::max(1, cvRound(r / 5)), cv::LINE_AA, draw::kShift);
    }
    draw::disc(image_, x, y, r, colour);
}

void Glyphs::hedge(double x, double y, double r) {
    const cv::Rect square(cvRound(x - r), cvRound(y - r), cvRound(2 * r), cvRound(2 * r));
    cv::rectangle(image_, square, draw::bgr(draw::shade(s_.hedge, 0.7)), cv::FILLED);
    // Round bushes in three rows, darker below, lighter on top: a fixed pattern scaled to the square.
    for (int row = 0; row < 3; ++row)
        for (int k = 0; k < 3 + row % 2; ++k) {
            const double bx = x - r + (k + (row % 2 == 0 ? 0.5 : 0.0)) * (2 * r / 3);
            const double by = y - r + (row + 0.5) * (2 * r / 3);
            draw::disc(image_, bx, by, 0.42 * r, draw::shade(s_.hedge, 0.85 + 0.1 * row));
            draw::disc(image_, bx - 0.1 * r, by - 0.1 * r, 0.22 * r, draw::shade(s_.hedge, 1.15));
        }
    cv::rectangle(image_, square, draw::bgr(draw::shade(s_.hedge, 0.55)), std::max(1, cvRound(r / 12)), cv::LINE_AA);
}

void Glyphs::charger(double x, double y, double r) {
    const cv::Rect pad(cvRound(x - 0.8 * r), cvRound(y - 0.8 * r), cvRound(1.6 * r), cvRound(1.6 * r));
    draw::roundedRect(image_, pad, cvRound(0.25 * r), draw::mix(s_.charger, {255, 255, 255}, 0.55));
    draw::roundedRect(image_, pad, cvRound(0.25 * r), draw::shade(s_.charger, 0.75), std::max(1, cvRound(r / 10)));
    bolt(x, y, 0.55 * r, draw::shade(s_.charger, 0.8));
}

void Glyphs::bolt(double x, double y, double r, draw::Rgb colour) {
    // A zigzag: down from the upper right to the middle, a step left, down to the lower left tip, back up.
    const std::vector<cv::Point> points{
        draw::subpixel(x + 0.25 * r, y - r),        draw::subpixel(x - 0.45 * r, y + 0.1 * r),
        draw::subpixel(x - 0.02 * r, y + 0.1 * r),  draw::subpixel(x - 0.25 * r, y + r),
        draw::subpixel(x + 0.45 * r, y - 0.15 * r), draw::subpixel(x + 0.02 * r, y - 0.15 * r)};
    draw::fillPolygon(image_, points, colour, draw::shade(colour, 0.7), std::max(1, cvRound(r / 8)));
}

void Glyphs::cross(double x, double y, double r, draw::Rgb colour) {
    const int width = std::max(2, cvRound(r / 3));
    for (int side : {-1, 1})
        cv::line(image_, draw::subpixel(x - r, y - side * r), draw::subpixel(x + r, y + side * r), draw::bgr(colour),
                 width, cv::LINE_AA, draw::kShift);
}

void Glyphs::cloud(double x, double y, double r, bool drops) {
    const draw::Rgb colour{150, 160, 178};
    if (drops)
        for (int i = -1; i <= 1; ++i)
            cv::line(image_, draw::subpixel(x + i * 0.55 * r, y + 0.45 * r),
                     draw::subpixel(x + i * 0.55 * r - 0.2 * r, y + 1.1 * r), draw::bgr(s_.rain),
                     std::max(1, cvRound(r / 6)), cv::LINE_AA, draw::kShift);
    draw::disc(image_, x - 0.5 * r, y + 0.05 * r, 0.5 * r, colour);
    draw::disc(image_, x + 0.05 * r, y - 0.3 * r, 0.62 * r, colour);
    draw::disc(image_, x + 0.6 * r, y + 0.05 * r, 0.45 * r, colour);
    cv::rectangle(image_, cv::Rect(cvRound(x - 0.5 * r), cvRound(y), cvRound(1.1 * r), cvRound(0.5 * r)),
                  draw::bgr(colour), cv::FILLED, cv::LINE_AA);
}

void Glyphs::ring(double x, double y, double r, draw::Rgb colour) {
    cv::circle(image_, draw::subpixel(x, y), cvRound(r * (1 << draw::kShift)), draw::bgr(colour),
               std::max(2, cvRound(r / 4)), cv::LINE_AA, draw::kShift);
}

bool Glyphs::actionArrow(const std::string& action, double x, double y, double r, draw::Rgb colour) {
    double dx = 0, dy = 0;
    if (action == "N")
        dy = -1;
    else if (action == "S")
        dy = 1;
    else if (action == "E")
        dx = 1;
    else if (action == "W")
        dx = -1;
    else
        return false;
    cv::arrowedLine(image_, draw::subpixel(x - r * dx, y - r * dy), draw::subpixel(x + r * dx, y + r * dy),
                    draw::bgr(colour), std::max(2, cvRound(r / 4)), cv::LINE_AA, draw::kShift, 0.45);
    return true;
}

}  // namespace poplar::render
