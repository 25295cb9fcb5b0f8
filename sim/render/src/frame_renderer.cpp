#include "poplar/render/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "glyphs.h"
#include "poplar/base/errors.h"
#include "poplar/base/random.h"
#include "poplar/draw/cv_image.h"
#include "poplar/draw/primitives.h"

namespace poplar::render {

namespace {

constexpr int kMinWidth = 320;
constexpr int kMinHeight = 180;

FrameLayout computeLayout(int width, int height, int columns, int rows) {
    FrameLayout l;
    l.unit = std::min(width / 1280.0, height / 720.0);
    const int margin = static_cast<int>(std::lround(32 * l.unit));
    const int labels = static_cast<int>(std::lround(24 * l.unit));  // room for the cell coordinates
    const int panelWidth = std::max(static_cast<int>(std::lround(300 * l.unit)), static_cast<int>(0.3 * width));
    const int areaX = margin + labels, areaY = margin;
    const int areaWidth = width - areaX - 2 * margin - panelWidth;
    const int areaHeight = height - areaY - margin - labels;
    l.cellPixels = std::max(1, std::min(areaWidth / columns, areaHeight / rows));
    l.grid = {areaX, areaY + (areaHeight - l.cellPixels * rows) / 2, l.cellPixels * columns, l.cellPixels * rows};
    const int panelX = l.grid.x + l.grid.width + margin;
    l.panel = {panelX, margin, width - margin - panelX, height - 2 * margin};
    return l;
}

cv::Rect toCv(const draw::PixelRect& r) { return {r.x, r.y, r.width, r.height}; }

/// Direction (radians, pixel frame: x right, y down) the bee faces: its velocity, else its last clear motion.
double beeHeading(std::span<const sim::Snapshot> history) {
    for (auto it = history.rbegin(); it != history.rend(); ++it) {
        const double threshold = 0.05 * it->cellSize;
        if (it->beeVelocity.norm() > threshold) return std::atan2(-it->beeVelocity.y, it->beeVelocity.x);
    }
    return 0;
}

/// Direction bird b faces: from an earlier position to the current one; west before it has moved.
double birdHeading(std::span<const sim::Snapshot> history, std::size_t b) {
    const sim::Vec2 now = history.back().birds[b];
    for (auto it = history.rbegin(); it != history.rend(); ++it) {
        const sim::Vec2 d = now - it->birds[b];
        if (d.norm() > 0.02 * it->cellSize) return std::atan2(-d.y, d.x);
    }
    return std::numbers::pi;
}

}  // namespace

/// Paints one frame on an OpenCV matrix; the garden part and the HUD share its geometry and glyphs.
class FramePainter {
  public:
    FramePainter(const FrameRenderer& r, cv::Mat& image)
        : r_(r), s_(r.options().style), l_(r.layout()), image_(image), glyphs_(image, s_) {}

    void garden() {
        const auto& sc = r_.scenario();
        for (int y = 0; y < sc.height; ++y)
            for (int x = 0; x < sc.width; ++x)
                cv::rectangle(image_, cellRect({x, y}), draw::bgr((x + y) % 2 == 0 ? s_.cellEven : s_.cellOdd),
                              cv::FILLED);
        birdRegions();
        const int thin = std::max(1, static_cast<int>(std::lround(l_.unit)));
        for (int x = 1; x < sc.width; ++x) {
            const int px = l_.grid.x + x * l_.cellPixels;
            cv::line(image_, {px, l_.grid.y}, {px, l_.grid.y + l_.grid.height - 1}, draw::bgr(s_.gridLine), thin);
        }
        for (int y = 1; y < sc.height; ++y) {
            const int py = l_.grid.y + y * l_.cellPixels;
            cv::line(image_, {l_.grid.x, py}, {l_.grid.x + l_.grid.width - 1, py}, draw::bgr(s_.gridLine), thin);
        }
        for (const sim::Cell& c : sc.obstacles) {
            const sim::Vec2 p = cellCentre(c);
            glyphs_.hedge(p.x, p.y, 0.5 * l_.cellPixels);
        }
        for (const sim::Cell& c : sc.chargers) {
            const sim::Vec2 p = cellCentre(c);
            glyphs_.charger(p.x, p.y, 0.5 * l_.cellPixels);
        }
        cv::rectangle(image_, toCv(l_.grid), draw::bgr(draw::shade(s_.gridLine, 0.8)), 2 * thin);
        coordinates();
        for (std::size_t k = 0; k < sc.flowers.size(); ++k)
            for (const sim::Cell& c : sc.flowers[k].cells) {
                const sim::Vec2 p = cellCentre(c);
                const draw::Rgb grass = (c.x + c.y) % 2 == 0 ? s_.cellEven : s_.cellOdd;
                glyphs_.soil(p.x, p.y, 0.40 * l_.cellPixels, draw::mix(grass, s_.paper, 0.3));
                glyphs_.flower(k, p.x, p.y, 0.27 * l_.cellPixels);
            }
    }

    void trail(std::span<const sim::Snapshot> history) {
        const sim::Snapshot& now = history.back();
        const double window = s_.trailSeconds;
        std::size_t first = history.size() - 1;
        while (first > 0 && now.time - history[first - 1].time <= window) --first;
        if (first + 1 >= history.size()) return;
        const double width = beePixels(now) * 0.45;
        // Only the trail's bounding box (within the garden) is blended.
        double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
        for (std::size_t i = first; i < history.size(); ++i) {
            const sim::Vec2 p = r_.toPixel(history[i].bee);
            x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
        }
        const cv::Rect area = cv::Rect(cvFloor(x0 - width), cvFloor(y0 - width), cvCeil(x1 - x0 + 2 * width) + 2,
                                       cvCeil(y1 - y0 + 2 * width) + 2) &
                              toCv(l_.grid);
        if (area.empty()) return;
        cv::Mat alpha(area.size(), CV_8UC1, cv::Scalar(0));
        for (std::size_t i = first; i + 1 < history.size(); ++i) {
            const double fresh = 1.0 - (now.time - history[i + 1].time) / window;
            const sim::Vec2 a = r_.toPixel(history[i].bee), b = r_.toPixel(history[i + 1].bee);
            const int thickness = std::max(2, static_cast<int>(std::lround(width * (0.35 + 0.65 * fresh))));
            cv::line(alpha, draw::subpixel(a.x - area.x, a.y - area.y), draw::subpixel(b.x - area.x, b.y - area.y),
                     cv::Scalar(255 * 0.85 * fresh), thickness, cv::LINE_AA, draw::kShift);
        }
        cv::Mat w2;
        alpha.convertTo(w2, CV_32F, 1.0 / 255);
        const cv::Mat w1 = 1.0 - w2;
        const cv::Mat solid = draw::filled(area.height, area.width, s_.trail);
        cv::Mat target = image_(area);
        cv::blendLinear(target, solid, w1, w2, target);
    }

    /// The bee; glowing while it charges, crossed out when its step failed.
    void bee(std::span<const sim::Snapshot> history) {
        const sim::Snapshot& now = history.back();
        const sim::Vec2 p = r_.toPixel(now.bee);
        const double r = beePixels(now);
        if (now.actionName == "C" && !now.failed)
            draw::blended(image_, toCv(l_.grid), 0.55, [&](cv::Mat& layer, cv::Point2d o) {
                draw::disc(layer, p.x - o.x, p.y - o.y, 2.2 * r, s_.charger);
            });
        glyphs_.bee(p.x, p.y, r, beeHeading(history));
        if (now.failed) glyphs_.cross(p.x, p.y, 1.6 * r, s_.failure);
    }

    /// The birds; when the bee hides, the hiding marker round the bird nearest to it (the one in its cell).
    void birds(std::span<const sim::Snapshot> history) {
        const sim::Snapshot& now = history.back();
        const double radius = now.birdRadius / now.cellSize * l_.cellPixels;
        std::size_t nearest = 0;
        for (std::size_t b = 0; b < now.birds.size(); ++b) {
            const sim::Vec2 p = r_.toPixel(now.birds[b]);
            glyphs_.bird(p.x, p.y, radius, birdHeading(history, b));
            if ((now.birds[b] - now.bee).norm() < (now.birds[nearest] - now.bee).norm()) nearest = b;
        }
        if (now.hidden && !now.birds.empty()) hidingMarker(r_.toPixel(now.birds[nearest]), radius);
    }

    /// Rain darkens the ground (under the bee and the bird); the drops fall over everything.
    void rainTint() { draw::tint(image_, toCv(l_.grid), s_.rain, s_.rainAlpha); }

    void rainDrops(const sim::Snapshot& now) {
        const cv::Rect area = toCv(l_.grid);
        const double cell = l_.cellPixels;
        const int drops = 8 * r_.scenario().width * r_.scenario().height;
        const int thickness = std::max(1, static_cast<int>(std::lround(2 * l_.unit)));
        draw::blended(image_, area, 0.65, [&](cv::Mat& garden, cv::Point2d) {
            for (int i = 0; i < drops; ++i) {
                base::CounterRng rng(0x7261696eULL,
                                     static_cast<std::uint64_t>(i));  // a fixed pattern, falling with time
                const double u = rng.uniform(), v = rng.uniform(), speed = (3.5 + 2.0 * rng.uniform()) * cell;
                const double x = std::fmod(u * area.width + 0.25 * speed * now.time, area.width);
                const double y = std::fmod(v * area.height + speed * now.time, area.height);
                const double len = (0.12 + 0.06 * rng.uniform()) * cell;
                cv::line(garden, draw::subpixel(x, y), draw::subpixel(x - 0.25 * len, y + len), draw::bgr(s_.raindrop),
                         thickness, cv::LINE_AA, draw::kShift);
            }
        });
    }

    void hud(const sim::Snapshot& now);
    void summary(const OutcomeCard& summary, sim::Vec2 bee);

  private:
    cv::Rect cellRect(sim::Cell c) const {
        return {l_.grid.x + c.x * l_.cellPixels, l_.grid.y + (r_.scenario().height - 1 - c.y) * l_.cellPixels,
                l_.cellPixels, l_.cellPixels};
    }
    sim::Vec2 cellCentre(sim::Cell c) const {
        const double s = r_.scenario().sim.cellSize;
        return r_.toPixel({(c.x + 0.5) * s, (c.y + 0.5) * s});
    }
    double beePixels(const sim::Snapshot& now) const { return now.beeRadius / now.cellSize * l_.cellPixels; }
    int px(double reference) const { return static_cast<int>(std::lround(reference * l_.unit)); }
    draw::Font font(double scale, int thickness = 1) const { return {scale * l_.unit, l_.unit < 0.6 ? 1 : thickness}; }

    void birdRegions() {
        for (const sim::Bird& bird : r_.scenario().birds) birdRegion(bird);
    }

    void birdRegion(const sim::Bird& bird) {
        const draw::Rgb edge = draw::shade(s_.birdRegion, 0.9);
        for (const sim::Cell& c : bird.region) {
            const cv::Rect cell = cellRect(c);
            draw::tint(image_, cell, s_.birdRegion, s_.birdRegionAlpha);
            // Diagonal hatching, clipped to the cell.
            cv::Mat roi = image_(cell);
            const int step = std::max(6, l_.cellPixels / 8);
            const int width = std::max(1, px(2));
            draw::blended(roi, {0, 0, cell.width, cell.height}, 0.3, [&](cv::Mat& layer, cv::Point2d) {
                for (int k = -cell.height; k < cell.width; k += step)
                    cv::line(layer, {k, cell.height}, {k + cell.height, 0}, draw::bgr(s_.birdRegion), width,
                             cv::LINE_AA);
            });
        }
        // Outline the region: the cell edges that no neighbour in the region shares.
        const int thickness = std::max(2, px(2.5));
        for (const sim::Cell& c : bird.region) {
            const cv::Rect r = cellRect(c);
            const cv::Point tl = r.tl(), tr{r.x + r.width, r.y}, bl{r.x, r.y + r.height}, br = r.br();
            auto edgeTo = [&](sim::Cell n, cv::Point a, cv::Point b) {
                if (!bird.roams(n)) cv::line(image_, a, b, draw::bgr(edge), thickness, cv::LINE_AA);
            };
            edgeTo({c.x, c.y + 1}, tl, tr);
            edgeTo({c.x, c.y - 1}, bl, br);
            edgeTo({c.x - 1, c.y}, tl, bl);
            edgeTo({c.x + 1, c.y}, tr, br);
        }
    }

    void coordinates() {
        const auto& sc = r_.scenario();
        const draw::Font f = font(0.45);
        for (int x = 0; x < sc.width; ++x)
            draw::drawText(image_, std::to_string(x),
                           {l_.grid.x + x * l_.cellPixels + l_.cellPixels / 2, l_.grid.y + l_.grid.height + px(20)}, f,
                           s_.mutedText, draw::Align::Centre);
        for (int y = 0; y < sc.height; ++y) {
            const cv::Rect r = cellRect({0, y});
            draw::drawText(image_, std::to_string(y), {l_.grid.x - px(10), r.y + r.height / 2 + px(6)}, f, s_.mutedText,
                           draw::Align::Right);
        }
    }

    void hidingMarker(sim::Vec2 centre, double birdRadius) {
        const double ring = 1.5 * birdRadius;
        const int thickness = std::max(2, px(3));
        const cv::Point c = draw::subpixel(centre.x, centre.y);
        const int radius = cvRound(ring * (1 << draw::kShift));
        for (int k = 0; k < 16; ++k)
            cv::ellipse(image_, c, {radius, radius}, 0, k * 22.5, k * 22.5 + 13, draw::bgr(s_.hiding), thickness,
                        cv::LINE_AA, draw::kShift);
        const std::string label = "bee hiding";
        const draw::Font f = font(0.5);
        const cv::Size size = draw::measureText(label, f);
        const int pad = px(6);
        const cv::Rect pill(cvRound(centre.x) - size.width / 2 - pad, cvRound(centre.y - ring) - size.height - 3 * pad,
                            size.width + 2 * pad, size.height + 2 * pad);
        draw::roundedRect(image_, pill, pill.height / 2, s_.hiding);
        draw::drawText(image_, label, {cvRound(centre.x), pill.y + pad + size.height}, f, {255, 255, 255},
                       draw::Align::Centre);
    }

    // HUD pieces.
    void hudLabel(const std::string& text, int y) const {
        draw::drawText(image_, text, {l_.panel.x + px(22), y}, font(0.42), s_.mutedText);
    }
    void classChips(const std::string& current, int x, int y, int right);
    /// The legend in two columns (flower kinds; the other marks), its bottom row ending `bottom`.
    void legend(int bottom);

    const FrameRenderer& r_;
    const Style& s_;
    const FrameLayout& l_;
    cv::Mat& image_;
    Glyphs glyphs_;
};

void FramePainter::classChips(const std::string& current, int x, int y, int right) {
    const auto& names = r_.options().classNames;
    const std::vector<std::string> shown = names.empty() ? std::vector<std::string>{current} : names;
    const draw::Font f = font(0.5);
    const int pad = px(9), height = px(26), gap = px(6);
    int cx = x, cy = y - height + px(7);
    for (std::size_t i = 0; i < shown.size(); ++i) {
        const bool active = shown[i] == current;
        const draw::Rgb colour = names.empty() ? s_.mutedText : s_.classColour(i);
        const cv::Size size = draw::measureText(shown[i], f);
        const int w = size.width + 2 * pad;
        if (cx + w > right && cx > x) {
            cx = x;
            cy += height + gap;
        }
        const cv::Rect chip(cx, cy, w, height);
        if (active) {
            draw::roundedRect(image_, chip, height / 2, colour);
            draw::drawText(image_, shown[i], {cx + pad, cy + (height + size.height) / 2}, f, {255, 255, 255});
        } else {
            draw::roundedRect(image_, chip, height / 2, draw::mix(colour, s_.paper, 0.55), std::max(1, px(1.5)));
            draw::drawText(image_, shown[i], {cx + pad, cy + (height + size.height) / 2}, f,
                           draw::mix(colour, s_.paper, 0.45));
        }
        cx += w + gap;
    }
}

void FramePainter::legend(int bottom) {
    const auto& sc = r_.scenario();
    const int x0 = l_.panel.x + px(22), columnWidth = (l_.panel.width - 2 * px(22)) / 2;
    const int rowHeight = px(30), icon = px(11);
    const bool hedges = !sc.obstacles.empty(), chargers = !sc.chargers.empty();
    const int others = 5 + (hedges ? 1 : 0) + (chargers ? 1 : 0);
    const int rows = std::max(static_cast<int>(sc.flowers.size()), others);
    const int top = bottom - px(14) - rows * rowHeight;
    const draw::Font f = font(0.48);
    cv::line(image_, {x0, top - px(24)}, {l_.panel.x + l_.panel.width - px(22), top - px(24)},
             draw::bgr(draw::shade(s_.paper, 0.9)), std::max(1, px(1)));
    hudLabel("LEGEND", top);
    int row = 0;
    auto item = [&](int column, int r, const std::string& text, auto&& drawIcon) {
        const int cx = x0 + column * columnWidth + icon, cy = top + px(14) + r * rowHeight + rowHeight / 2;
        drawIcon(static_cast<double>(cx), static_cast<double>(cy));
        draw::drawText(image_, text, {cx + icon + px(10), cy + px(6)},
                       draw::fitText(text, f, columnWidth - 2 * icon - px(14)), s_.text);
    };
    for (std::size_t k = 0; k < sc.flowers.size(); ++k)
        item(0, row++, sc.flowers[k].name, [&](double x, double y) { glyphs_.flower(k, x, y, icon); });
    int other = 0;
    item(1, other++, "bee", [&](double x, double y) { glyphs_.bee(x, y, icon * 0.8, 0); });
    item(1, other++, "bird", [&](double x, double y) { glyphs_.bird(x, y, icon * 0.95, std::numbers::pi); });
    item(1, other++, "bird's region", [&](double x, double y) {
        const cv::Rect sw(cvRound(x) - icon, cvRound(y) - icon, 2 * icon, 2 * icon);
        cv::rectangle(image_, sw, draw::bgr(draw::mix(s_.cellEven, s_.birdRegion, s_.birdRegionAlpha)), cv::FILLED);
        for (int k = -sw.height; k < sw.width; k += std::max(3, px(6)))
            cv::line(image_, {sw.x + std::max(0, k), sw.y + sw.height - std::max(0, -k)},
                     {sw.x + std::min(sw.width, k + sw.height), sw.y + std::max(0, k + sw.height - sw.width)},
                     draw::bgr(draw::mix(s_.cellEven, s_.birdRegion, 0.45)), 1, cv::LINE_AA);
        cv::rectangle(image_, sw, draw::bgr(draw::shade(s_.birdRegion, 0.9)), std::max(1, px(2)));
    });
    if (hedges) item(1, other++, "obstacle", [&](double x, double y) { glyphs_.hedge(x, y, icon); });
    if (chargers) item(1, other++, "charger", [&](double x, double y) { glyphs_.charger(x, y, icon * 1.2); });
    item(1, other++, "bee's trail", [&](double x, double y) {
        for (int k = 0; k < 4; ++k) {
            const double t = k / 4.0;
            cv::line(image_, draw::subpixel(x - icon + t * 2 * icon, y),
                     draw::subpixel(x - icon + (t + 0.25) * 2 * icon, y),
                     draw::bgr(draw::mix(s_.paper, s_.trail, 0.25 + 0.6 * t)), std::max(2, px(4)), cv::LINE_AA,
                     draw::kShift);
        }
    });
    item(1, other++, "rain", [&](double x, double y) { glyphs_.cloud(x, y, icon, true); });
    POPLAR_ASSERT(other == others, "the legend's second column has one row per mark");
}

void FramePainter::hud(const sim::Snapshot& now) {
    const draw::PixelRect& p = l_.panel;
    const cv::Rect card = toCv(p);
    draw::roundedRect(image_, card, px(14), {255, 255, 255});
    draw::roundedRect(image_, card, px(14), draw::shade(s_.paper, 0.9), std::max(1, px(1.5)));
    const int x0 = p.x + px(22), x1 = p.x + p.width - px(22), width = x1 - x0;
    const int valueX = x0 + px(118);
    int y = p.y + px(44);

    const std::string title = r_.options().title.empty() ? r_.scenario().name : r_.options().title;
    draw::drawText(image_, title, {x0, y}, draw::fitText(title, font(0.95, 2), width), s_.text);
    if (!r_.options().subtitle.empty()) {
        y += px(26);
        draw::drawText(image_, r_.options().subtitle, {x0, y}, draw::fitText(r_.options().subtitle, font(0.46), width),
                       s_.mutedText);
    }
    y += px(18);
    cv::line(image_, {x0, y}, {x1, y}, draw::bgr(draw::shade(s_.paper, 0.9)), std::max(1, px(1)));

    const int row = px(42);
    const draw::Font value = font(0.62);
    y += px(36);
    hudLabel("STEP", y);
    draw::drawText(image_, std::to_string(now.step), {valueX, y}, value, s_.text);
    char clock[32];
    std::snprintf(clock, sizeof clock, "t = %.2f s", now.time);
    draw::drawText(image_, clock, {x1, y}, font(0.46), s_.mutedText, draw::Align::Right);

    y += row;
    hudLabel("BATTERY", y);
    if (now.actionName == "C" && !now.failed) glyphs_.bolt(valueX - px(14), y - px(7), px(9), s_.charger);
    {
        const int full = std::max(1, r_.scenario().battery);
        const double fraction = std::clamp(static_cast<double>(now.battery) / full, 0.0, 1.0);
        const std::string count = std::to_string(now.battery) + " / " + std::to_string(full);
        const int textWidth = draw::measureText("00 / 00", font(0.5)).width;
        const cv::Rect bar(valueX, y - px(16), x1 - valueX - textWidth - px(12), px(18));
        draw::roundedRect(image_, bar, px(5), draw::shade(s_.paper, 0.93));
        const cv::Rect filled(bar.x, bar.y, std::max(0, static_cast<int>(std::lround(bar.width * fraction))),
                              bar.height);
        if (filled.width > 0)
            draw::roundedRect(image_, filled, px(5),
                              draw::mix(s_.batteryLow, s_.batteryFull, std::min(1.0, fraction * 1.6)));
        draw::roundedRect(image_, bar, px(5), draw::shade(s_.paper, 0.7), std::max(1, px(1.2)));
        draw::drawText(image_, count, {x1, y}, font(0.5), s_.text, draw::Align::Right);
    }

    y += row;
    hudLabel("WEATHER", y);
    if (now.raining)
        glyphs_.cloud(valueX + px(14), y - px(7), px(13), true);
    else
        glyphs_.sun(valueX + px(14), y - px(7), px(10));
    draw::drawText(image_, now.raining ? "raining" : "dry", {valueX + px(40), y}, value, s_.text);

    y += row;
    hudLabel("ACTION", y);
    const bool arrow = glyphs_.actionArrow(now.actionName, valueX + px(12), y - px(8), px(11), s_.text);
    draw::drawText(image_, now.actionName.empty() ? "-" : now.actionName, {valueX + (arrow ? px(36) : 0), y}, value,
                   s_.text);

    y += row;
    hudLabel("AUTOMATON", y);
    draw::drawText(image_, now.pdfaState.empty() ? "-" : now.pdfaState, {valueX, y}, value, s_.text);

    y += row;
    hudLabel("CLASS", y);
    classChips(now.className, valueX, y, x1);

    y += row;
    if (now.failed) {
        glyphs_.cross(valueX + px(11), y - px(7), px(8), s_.failure);
        draw::drawText(image_, "the step failed: the run ends", {valueX + px(30), y}, font(0.5), s_.failure);
    } else if (now.hidden) {
        glyphs_.ring(valueX + px(11), y - px(7), px(10), s_.hiding);
        draw::drawText(image_, "hiding under the bird", {valueX + px(30), y}, font(0.5), s_.hiding);
    }

    legend(p.y + p.height - px(22));
}

void FramePainter::summary(const OutcomeCard& summary, sim::Vec2 bee) {
    const cv::Rect grid = toCv(l_.grid);
    draw::tint(image_, grid, {18, 22, 30}, 0.45);
    const auto& names = r_.options().classNames;
    const auto found = std::find(names.begin(), names.end(), summary.className);
    const draw::Rgb colour =
        found == names.end() ? s_.mutedText : s_.classColour(static_cast<std::size_t>(found - names.begin()));

    const int width = static_cast<int>(grid.width * 0.72);
    const int lines = static_cast<int>(summary.details.size());
    const int height = px(230) + lines * px(28);
    // In the half of the garden away from the bee, so that its final position stays visible.
    const int margin = px(24);
    const bool beeAbove = r_.toPixel(bee).y < grid.y + grid.height / 2.0;
    const cv::Rect card(grid.x + (grid.width - width) / 2,
                        beeAbove ? grid.y + grid.height - height - margin : grid.y + margin, width, height);
    // A card in the class's colour, white below a band at its top.
    const int band = px(14), radius = px(18);
    draw::roundedRect(image_, card, radius, colour);
    draw::roundedRect(image_, {card.x, card.y + band, card.width, card.height - band}, radius, {255, 255, 255});
    cv::rectangle(image_, cv::Rect(card.x, card.y + band, card.width, radius), draw::bgr({255, 255, 255}), cv::FILLED);

    const int cx = card.x + card.width / 2;
    int y = card.y + px(62);
    draw::drawText(image_, "OUTCOME CLASS", {cx, y}, font(0.5), s_.mutedText, draw::Align::Centre);
    y += px(70);
    const std::string name = summary.className.empty() ? "-" : summary.className;
    draw::drawText(image_, name, {cx, y}, draw::fitText(name, font(2.0, 3), card.width - px(40)), colour,
                   draw::Align::Centre);
    y += px(46);
    char line[96];
    if (summary.predicted >= 0)
        std::snprintf(line, sizeof line, "the policy predicts P(%s) = %.3f", name.c_str(), summary.predicted);
    else
        std::snprintf(line, sizeof line, "no prediction for P(%s)", name.c_str());
    draw::drawText(image_, line, {cx, y}, draw::fitText(line, font(0.66), card.width - px(40)), s_.text,
                   draw::Align::Centre);
    y += px(32);
    std::snprintf(line, sizeof line, "reached after %d decision step%s", summary.steps, summary.steps == 1 ? "" : "s");
    draw::drawText(image_, line, {cx, y}, draw::fitText(line, font(0.5), card.width - px(40)), s_.mutedText,
                   draw::Align::Centre);
    for (const std::string& detail : summary.details) {
        y += px(28);
        draw::drawText(image_, detail, {cx, y}, draw::fitText(detail, font(0.46), card.width - px(40)), s_.mutedText,
                       draw::Align::Centre);
    }
}

FrameRenderer::FrameRenderer(const sim::Scenario& scenario, RenderOptions options)
    : scenario_(scenario), options_(std::move(options)) {
    if (options_.width < kMinWidth || options_.height < kMinHeight)
        throw base::InputError(base::SourceLocation{"", 0, "--size"},
                               "the frame must be at least " + std::to_string(kMinWidth) + " x " +
                                   std::to_string(kMinHeight) + " pixels, not " + std::to_string(options_.width) +
                                   " x " + std::to_string(options_.height));
    if (scenario_.width <= 0 || scenario_.height <= 0)
        throw base::InputError(base::SourceLocation{scenario_.sourceFile, 0, "garden"},
                               "the grid has no cells to draw");
    POPLAR_ASSERT(scenario_.sim.cellSize > 0, "cell size must be positive");
    POPLAR_ASSERT(!options_.style.flowerColours.empty() && !options_.style.classColours.empty(),
                  "style palettes must not be empty");
    layout_ = computeLayout(options_.width, options_.height, scenario_.width, scenario_.height);
}

sim::Vec2 FrameRenderer::toPixel(sim::Vec2 m) const {
    const double scale = layout_.cellPixels / scenario_.sim.cellSize;
    return {layout_.grid.x + m.x * scale, layout_.grid.y + layout_.grid.height - m.y * scale};
}

draw::Image FrameRenderer::draw(std::span<const sim::Snapshot> history) const {
    POPLAR_ASSERT(!history.empty(), "a frame needs at least one snapshot");
    cv::Mat image = draw::filled(options_.height, options_.width, options_.style.paper);
    FramePainter painter(*this, image);
    painter.garden();
    painter.trail(history);
    const bool raining = history.back().raining;
    if (raining) painter.rainTint();
    painter.bee(history);
    painter.birds(history);
    if (raining) painter.rainDrops(history.back());
    painter.hud(history.back());
    return draw::fromMat(image);
}

draw::Image FrameRenderer::drawSummary(std::span<const sim::Snapshot> history, const OutcomeCard& summary) const {
    cv::Mat image = draw::toMat(draw(history));
    FramePainter(*this, image).summary(summary, history.back().bee);
    return draw::fromMat(image);
}

}  // namespace poplar::render
