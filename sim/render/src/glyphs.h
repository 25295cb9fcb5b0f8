#pragma once
// The marks a frame is made of (flowers, bee, bird, hedge, charger, weather and action icons), drawn at any size so
// that the garden and the legend use the same pictures. Internal to poplar::render.

#include <opencv2/core.hpp>
#include <string>

#include "poplar/render/style.h"

namespace poplar::render {

class Glyphs {
  public:
    Glyphs(cv::Mat& image, const Style& style) : image_(image), s_(style) {}

    /// Flower kind `kind`'s mark (Style::flowerShape, filled with Style::flowerColour), radius r, centre (x, y).
    void flower(std::size_t kind, double x, double y, double r);
    /// A soft patch of darker ground under a flower.
    void soil(double x, double y, double r, draw::Rgb colour);
    /// The bee: body of radius r facing `heading` (radians; pixel frame, y down). Its centre pixel is Style::bee.
    void bee(double x, double y, double r, double heading);
    /// The bird seen from above: body radius r, facing `heading`.
    void bird(double x, double y, double r, double heading);
    /// A hedge filling the square of half-side r around (x, y): an obstacle cell.
    void hedge(double x, double y, double r);
    /// A charging pad in the square of half-side r around (x, y): a framed light square with a lightning bolt.
    void charger(double x, double y, double r);
    /// A lightning bolt of height 2r centred on (x, y).
    void bolt(double x, double y, double r, draw::Rgb colour);
    /// A cross of half-size r (a step that failed).
    void cross(double x, double y, double r, draw::Rgb colour);
    void sun(double x, double y, double r);
    void cloud(double x, double y, double r, bool drops);
    void ring(double x, double y, double r, draw::Rgb colour);
    /// An arrow for the moves N, S, E, W (north up); false, drawing nothing, for any other action.
    bool actionArrow(const std::string& action, double x, double y, double r, draw::Rgb colour);

  private:
    void shadow(double x, double y, double rx, double ry, double angle);
    cv::Mat& image_;
    const Style& s_;
};

}  // namespace poplar::render
