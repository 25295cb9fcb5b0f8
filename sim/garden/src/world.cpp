#include "poplar/garden/world.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "poplar/base/errors.h"

namespace poplar::sim {
namespace {

// Collision categories: bees meet walls and obstacles only; flower sensors meet nothing (birds have no fixture).
constexpr std::uint16_t kWallCategory = 0x1;  // walls and obstacles
constexpr std::uint16_t kBeeCategory = 0x2;
constexpr std::uint16_t kFlowerCategory = 0x4;

constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

b2Vec2 toB2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }
Vec2 fromB2(const b2Vec2& v) { return {v.x, v.y}; }

void require(bool ok, const Scenario& scenario, const std::string& key, const std::string& problem) {
    if (!ok) throw base::InputError(base::SourceLocation{scenario.sourceFile, 0, key}, problem);
}

void validate(const Scenario& s) {
    require(s.width >= 1 && s.height >= 1, s, "garden", "width and height must be at least 1");
    require(s.sim.cellSize > 0, s, "sim.cell_size", "must be positive");
    require(s.sim.stepSeconds > 0, s, "sim.step_seconds", "must be positive");
    require(s.sim.physicsHz > 0, s, "sim.physics_hz", "must be positive");
    const double steps = s.sim.stepSeconds * s.sim.physicsHz;
    require(std::abs(steps - std::round(steps)) < 1e-9 && std::round(steps) >= 1, s, "sim.physics_hz",
            "sim.step_seconds x sim.physics_hz must be a whole number of physics steps, not " + std::to_string(steps));
    require(s.flowers.size() <= planner::kMaxPropositions, s, "garden.flowers", "at most 64 kinds");
    auto inGrid = [&](Cell c) { return c.x >= 0 && c.x < s.width && c.y >= 0 && c.y < s.height; };
    auto cellText = [](Cell c) { return "cell (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")"; };
    for (const FlowerKind& kind : s.flowers) {
        for (const Cell& c : kind.cells)
            require(inGrid(c), s, "garden.flowers." + kind.name, cellText(c) + " is outside the grid");
    }
    for (const Cell& c : s.obstacles) require(inGrid(c), s, "garden.obstacles", cellText(c) + " is outside the grid");
}

}  // namespace

struct GardenWorld::Impl final : b2ContactListener {
    struct Slot {
        b2Body* bee = nullptr;
        std::vector<b2Body*> birds;
        FlightPlan beePlan;
        std::vector<FlightPlan> birdPlans;
        Vec2 wind;
        int phase = 0;               // physics steps since the last command (saturates after the decision step)
        long long physicsSteps = 0;  // since the last reset
        int wallContacts = 0;
    };

    Impl(const Scenario& scenario, int slotCount, const FlightParams& params)
        : birdCount(scenario.birds.size()),
          width(scenario.width),
          height(scenario.height),
          cell(scenario.sim.cellSize),
          controller(scenario.sim, params),
          world(b2Vec2(0, 0)) {
        world.SetContinuousPhysics(false);  // no TOI sub-steps: they would couple slots
        world.SetAllowSleeping(false);
        world.SetContactListener(this);
        addWalls();
        addObstacles(scenario);
        addFlowers(scenario);
        slots.resize(static_cast<std::size_t>(slotCount));
        for (int i = 0; i < slotCount; ++i) addSlot(i);
    }

    void addWalls() {
        b2BodyDef def;  // static, at the origin, unrotated: wall normals are exact axis vectors
        b2Body* walls = world.CreateBody(&def);
        const float w = static_cast<float>(width * cell), h = static_cast<float>(height * cell);
        // Thick enough that no single step (Box2D caps a step's translation at b2_maxTranslation) carries the bee
        // past a wall's midline, so a contact always pushes it back inside; the boxes overlap beyond the corners.
        const float t = 2 * (b2_maxTranslation + static_cast<float>(cell));
        const b2Vec2 centres[4] = {{-t / 2, h / 2}, {w + t / 2, h / 2}, {w / 2, -t / 2}, {w / 2, h + t / 2}};
        const b2Vec2 halves[4] = {{t / 2, h / 2 + t}, {t / 2, h / 2 + t}, {w / 2 + t, t / 2}, {w / 2 + t, t / 2}};
        for (int i = 0; i < 4; ++i) {
            b2PolygonShape box;
            box.SetAsBox(halves[i].x, halves[i].y, centres[i], 0);
            b2FixtureDef fixture;
            fixture.shape = &box;
            fixture.friction = 0;  // frictionless, with the bee's fixed rotation: contacts act along one axis
            fixture.restitution = 0;
            fixture.filter.categoryBits = kWallCategory;
            fixture.filter.maskBits = kBeeCategory;
            walls->CreateFixture(&fixture);
        }
    }

    /// One static box per obstacle cell, exactly the cell, frictionless like the walls.
    void addObstacles(const Scenario& scenario) {
        blocked.assign(static_cast<std::size_t>(width) * height, 0);
        b2BodyDef def;
        obstacleBody = world.CreateBody(&def);
        const float half = static_cast<float>(cell / 2);
        for (const Cell& c : scenario.obstacles) {
            blocked[static_cast<std::size_t>(c.x) + static_cast<std::size_t>(width) * c.y] = 1;
            b2PolygonShape box;
            box.SetAsBox(half, half, toB2(centreOf(c)), 0);
            b2FixtureDef fixture;
            fixture.shape = &box;
            fixture.friction = 0;
            fixture.restitution = 0;
            fixture.filter.categoryBits = kWallCategory;
            fixture.filter.maskBits = kBeeCategory;
            obstacleBody->CreateFixture(&fixture);
        }
    }

    void addFlowers(const Scenario& scenario) {
        b2BodyDef def;
        b2Body* body = world.CreateBody(&def);
        const float half = static_cast<float>(cell / 2);
        for (std::size_t kind = 0; kind < scenario.flowers.size(); ++kind) {
            for (const Cell& c : scenario.flowers[kind].cells) {
                b2PolygonShape square;
                square.SetAsBox(half, half, toB2(centreOf(c)), 0);
                b2FixtureDef fixture;
                fixture.shape = &square;
                fixture.isSensor = true;
                fixture.filter.categoryBits = kFlowerCategory;
                fixture.filter.maskBits = 0;  // never in a contact; read by TestPoint
                flowers.emplace_back(body->CreateFixture(&fixture), static_cast<int>(kind));
            }
        }
    }

    void addSlot(int index) {
        Slot& slot = slots[static_cast<std::size_t>(index)];
        const FlightParams& params = controller.params();

        b2BodyDef beeDef;
        beeDef.type = b2_dynamicBody;
        beeDef.fixedRotation = true;
        beeDef.allowSleep = false;
        slot.bee = world.CreateBody(&beeDef);
        b2CircleShape beeShape;
        beeShape.m_radius = static_cast<float>(params.beeRadius * cell);
        b2FixtureDef beeFixture;
        beeFixture.shape = &beeShape;
        beeFixture.density = 1;
        beeFixture.friction = 0;
        beeFixture.restitution = 0;
        beeFixture.filter.categoryBits = kBeeCategory;
        beeFixture.filter.maskBits = kWallCategory;
        beeFixture.userData.pointer = static_cast<std::uintptr_t>(index) + 1;  // 0 marks the walls
        slot.bee->CreateFixture(&beeFixture);
        b2MassData mass;
        mass.mass = static_cast<float>(params.beeMass);
        mass.center = b2Vec2(0, 0);
        mass.I = 0;
        slot.bee->SetMassData(&mass);

        // A bird meets nothing, so it needs no fixture: a fixture would only add a broad-phase proxy to move
        // every step (about a third of a slot's step cost). Its radius is FlightParams::birdRadius.
        b2BodyDef birdDef;
        birdDef.type = b2_kinematicBody;
        birdDef.allowSleep = false;
        for (std::size_t b = 0; b < birdCount; ++b) slot.birds.push_back(world.CreateBody(&birdDef));
        slot.birdPlans.resize(birdCount);
    }

    void reset(Slot& slot, Cell bee, const std::vector<Cell>& birds) {
        const Vec2 beeCentre = centreOf(bee);
        slot.bee->SetTransform(toB2(beeCentre), 0);
        slot.bee->SetLinearVelocity(b2Vec2(0, 0));
        slot.beePlan = {beeCentre, {}, false};
        for (std::size_t b = 0; b < birdCount; ++b) {
            const Vec2 birdCentre = centreOf(birds[b]);
            slot.birds[b]->SetTransform(toB2(birdCentre), 0);
            slot.birds[b]->SetLinearVelocity(b2Vec2(0, 0));
            slot.birdPlans[b] = {birdCentre, {}, false};
        }
        slot.wind = {};
        slot.phase = 0;
        slot.physicsSteps = 0;
        slot.wallContacts = 0;
    }

    // Counts contacts of bees with walls and obstacles: bees touch nothing else.
    void BeginContact(b2Contact* contact) override {
        const std::uintptr_t a = contact->GetFixtureA()->GetUserData().pointer;
        const std::uintptr_t b = contact->GetFixtureB()->GetUserData().pointer;
        ++slots[(a != 0 ? a : b) - 1].wallContacts;
    }

    // Disables the contact of a bee with an obstacle box's corner when a neighbouring box or wall shares that
    // corner's edges: that neighbour's face holds the bee there with an exact axis normal (see docs/simulator.md).
    void PreSolve(b2Contact* contact, const b2Manifold*) override {
        b2Fixture* box = contact->GetFixtureA();
        b2Fixture* bee = contact->GetFixtureB();
        if (bee->GetBody() == obstacleBody) std::swap(box, bee);
        if (box->GetBody() != obstacleBody) return;
        if (hiddenCorner(*static_cast<const b2PolygonShape*>(box->GetShape()), bee->GetBody()->GetPosition()))
            contact->SetEnabled(false);
    }

    /// Whether the bee's centre p lies in a corner region of the box (outside both of its half-open extents
    /// [lo, hi)) whose corner is shared with a blocked cell next to the box.
    bool hiddenCorner(const b2PolygonShape& box, b2Vec2 p) const {
        b2Vec2 lo = box.m_vertices[0], hi = lo;
        for (int i = 1; i < box.m_count; ++i) lo = b2Min(lo, box.m_vertices[i]), hi = b2Max(hi, box.m_vertices[i]);
        const bool besideX = lo.x <= p.x && p.x < hi.x, besideY = lo.y <= p.y && p.y < hi.y;
        if (besideX || besideY) return false;
        const Cell c = cellOf(fromB2(box.m_centroid));
        const int sx = p.x >= hi.x ? 1 : -1, sy = p.y >= hi.y ? 1 : -1;
        return !open({c.x + sx, c.y}) || !open({c.x, c.y + sy});
    }

    bool inside(Cell c) const { return c.x >= 0 && c.x < width && c.y >= 0 && c.y < height; }
    bool open(Cell c) const {
        return inside(c) && !blocked[static_cast<std::size_t>(c.x) + static_cast<std::size_t>(width) * c.y];
    }
    Vec2 centreOf(Cell c) const { return {(c.x + 0.5) * cell, (c.y + 0.5) * cell}; }
    Cell cellOf(Vec2 p) const {
        const auto clamp = [](double v, int n) { return static_cast<int>(std::clamp(std::floor(v), 0.0, n - 1.0)); };
        return {clamp(p.x / cell, width), clamp(p.y / cell, height)};
    }
    std::size_t index(int slot) const {
        POPLAR_ASSERT(slot >= 0 && slot < static_cast<int>(slots.size()), "slot index out of range");
        return static_cast<std::size_t>(slot);
    }
    Slot& at(int slot) { return slots[index(slot)]; }
    const Slot& at(int slot) const { return slots[index(slot)]; }

    std::size_t birdCount;
    int width;
    int height;
    double cell;
    FlightController controller;
    b2World world;
    std::vector<Slot> slots;
    std::vector<std::pair<b2Fixture*, int>> flowers;  // sensor square, flower kind
    b2Body* obstacleBody = nullptr;
    std::vector<char> blocked;  // per cell (x + width * y): an obstacle
};

GardenWorld::GardenWorld(const Scenario& scenario, int slots, const FlightParams& params) {
    validate(scenario);
    POPLAR_ASSERT(slots >= 1, "a world needs at least one slot");
    impl_ = std::make_unique<Impl>(scenario, slots, params);
    for (int i = 0; i < slots; ++i) resetSlot(i, scenario.beeStart, scenario.birdStarts());
}

GardenWorld::~GardenWorld() = default;
GardenWorld::GardenWorld(GardenWorld&&) noexcept = default;
GardenWorld& GardenWorld::operator=(GardenWorld&&) noexcept = default;

int GardenWorld::slots() const { return static_cast<int>(impl_->slots.size()); }
int GardenWorld::physicsStepsPerDecision() const { return impl_->controller.steps(); }
const FlightController& GardenWorld::controller() const { return impl_->controller; }

void GardenWorld::resetSlot(int slot, Cell bee, const std::vector<Cell>& birds) {
    POPLAR_ASSERT(birds.size() == impl_->birdCount, "one cell per bird");
    POPLAR_ASSERT(
        impl_->inside(bee) && std::all_of(birds.begin(), birds.end(), [&](Cell c) { return impl_->inside(c); }),
        "reset cells must lie in the grid");
    impl_->reset(impl_->at(slot), bee, birds);
}

void GardenWorld::command(int slot, Move move, const std::vector<Cell>& birdTargets, Vec2 wind) {
    POPLAR_ASSERT(birdTargets.size() == impl_->birdCount, "one target per bird");
    Impl::Slot& s = impl_->at(slot);
    const Cell from = impl_->cellOf(fromB2(s.bee->GetPosition()));
    const Cell to = neighbour(from, move);
    const Vec2 start = impl_->centreOf(from);
    if (impl_->open(to)) {
        s.beePlan = {start, impl_->centreOf(to) - start, false};
    } else {  // fly into the wall or the obstacle and back
        const double reach = impl_->controller.params().bumpReach * impl_->cell;
        s.beePlan = {start, {reach * (to.x - from.x), reach * (to.y - from.y)}, true};
    }
    for (std::size_t b = 0; b < impl_->birdCount; ++b) {
        POPLAR_ASSERT(impl_->inside(birdTargets[b]), "a bird's target must lie in the grid");
        const Vec2 birdStart = impl_->centreOf(impl_->cellOf(fromB2(s.birds[b]->GetPosition())));
        s.birdPlans[b] = {birdStart, impl_->centreOf(birdTargets[b]) - birdStart, false};
    }
    s.wind = wind;
    s.phase = 0;
}

void GardenWorld::step() {
    const FlightController& controller = impl_->controller;
    const int lastPhase = controller.steps() + 1;  // the plans hold from here on
    for (Impl::Slot& s : impl_->slots) {
        const Vec2 thrust =
            controller.thrust(s.beePlan, s.phase, fromB2(s.bee->GetPosition()), fromB2(s.bee->GetLinearVelocity()));
        s.bee->ApplyForceToCenter(toB2(thrust + s.wind), true);
        for (std::size_t b = 0; b < s.birds.size(); ++b)
            s.birds[b]->SetLinearVelocity(
                toB2(controller.glideVelocity(s.birdPlans[b], s.phase, fromB2(s.birds[b]->GetPosition()))));
        s.phase = std::min(s.phase + 1, lastPhase);
        ++s.physicsSteps;
    }
    impl_->world.Step(static_cast<float>(controller.dt()), kVelocityIterations, kPositionIterations);
}

SlotPose GardenWorld::pose(int slot) const {
    const Impl::Slot& s = impl_->at(slot);
    SlotPose pose{fromB2(s.bee->GetPosition()), fromB2(s.bee->GetLinearVelocity()), {}};
    for (const b2Body* bird : s.birds) pose.birds.push_back(fromB2(bird->GetPosition()));
    return pose;
}

Cell GardenWorld::beeCell(int slot) const { return cellOf(fromB2(impl_->at(slot).bee->GetPosition())); }

Cell GardenWorld::birdCell(int slot, std::size_t bird) const {
    const Impl::Slot& s = impl_->at(slot);
    POPLAR_ASSERT(bird < s.birds.size(), "bird index out of range");
    return cellOf(fromB2(s.birds[bird]->GetPosition()));
}

std::size_t GardenWorld::birds() const { return impl_->birdCount; }

Cell GardenWorld::cellOf(Vec2 position) const { return impl_->cellOf(position); }
Vec2 GardenWorld::centre(Cell c) const { return impl_->centreOf(c); }

planner::Label GardenWorld::flowersAt(int slot) const { return flowersAt(fromB2(impl_->at(slot).bee->GetPosition())); }

planner::Label GardenWorld::flowersAt(Vec2 point) const {
    planner::Label label = 0;
    const b2Vec2 p = toB2(point);
    for (const auto& [fixture, kind] : impl_->flowers) {
        if (fixture->TestPoint(p)) label |= planner::Label{1} << kind;
    }
    return label;
}

int GardenWorld::wallContacts(int slot) const { return impl_->at(slot).wallContacts; }

void GardenWorld::fillSnapshot(int slot, Snapshot& snapshot) const {
    const Impl::Slot& s = impl_->at(slot);
    const SlotPose p = pose(slot);
    snapshot.bee = p.bee;
    snapshot.beeVelocity = p.beeVelocity;
    snapshot.birds = p.birds;
    snapshot.beeRadius = impl_->controller.params().beeRadius * impl_->cell;
    snapshot.birdRadius = impl_->controller.params().birdRadius * impl_->cell;
    snapshot.cellSize = impl_->cell;
    snapshot.width = impl_->width;
    snapshot.height = impl_->height;
    snapshot.time = static_cast<double>(s.physicsSteps) * impl_->controller.dt();
}

}  // namespace poplar::sim

// Box2D 2.4.1 times every island it solves with b2Timer (for b2World::GetProfile): seven gettimeofday calls per
// island, i.e. per slot and physics step, over a third of a batched world's step cost. Nothing in poplar reads the
// profile, so these definitions replace Box2D's own: the shared library calls them through its PLT, which resolves
// to the executable's definitions; a static libbox2d then leaves out its b2_timer.o. They live in this file so
// that every program using GardenWorld links them. b2World::GetProfile() reads zeros.
b2Timer::b2Timer() = default;
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0; }
