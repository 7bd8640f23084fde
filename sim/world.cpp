#include "sim/world.hpp"

#include <algorithm>
#include <cmath>

namespace forager::sim {
namespace {
constexpr double kGravity = 98.1;  // dm/s^2
constexpr double kWhite = 75.0;    // ... on the white floor
constexpr double kBlend = 0.05;    // half a centimetre of grey at the line's edge

// What a fixture is, in its user data.
// Tall boxes (the hive, or an obstacle a scenario makes tall) echo the ultrasonic.
enum Kind : std::uintptr_t { kNone, kRobot, kBumper, kObstacle, kTallObstacle, kHive, kObjectBase = 100 };

std::uintptr_t kind_of(const b2Fixture* f) { return const_cast<b2Fixture*>(f)->GetUserData().pointer; } // Box2D 2.4 has no const accessor

b2Vec2 v2(Vec v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }

void add_box(b2Body* body, double hx, double hy, Vec centre, Kind kind, bool sensor, double density) {
    b2PolygonShape shape;
    shape.SetAsBox(static_cast<float>(hx), static_cast<float>(hy), v2(centre), 0.0f);
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.isSensor = sensor;
    fd.density = static_cast<float>(density);
    fd.friction = 0.3f;
    fd.userData.pointer = kind;
    body->CreateFixture(&fd);
}

// Nearest hit of a ray on the hive or a tall obstacle (what the ultrasonic
// sensor sees), as a fraction of the ray (1: none). Those are the ground body's
// echoing fixtures: each gets the b2Fixture::RayCast that b2World::RayCast
// would call for it, without walking the broad phase through every object and
// the robot's own fixtures on the way (the nearest hit is the same, bit for bit).
float sonar_fraction(const b2Body* ground, b2Vec2 from, b2Vec2 to) {
    b2RayCastInput input;
    input.p1 = from;
    input.p2 = to;
    input.maxFraction = 1.0f;
    float fraction = 1.0f;
    for (const b2Fixture* f = ground->GetFixtureList(); f; f = f->GetNext()) {
        const auto k = kind_of(f);
        if (k != kHive && k != kTallObstacle) continue;
        b2RayCastOutput out;
        if (f->RayCast(&out, input, 0)) fraction = std::min(fraction, out.fraction);
    }
    return fraction;
}
} // namespace

// This robot's odometry errors, from a stream of their own (the sensors' noise is another).
World::Odometry World::draw_odometry(const RobotSpec& spec, std::uint64_t seed, double heading) {
    Rng rng = Rng::seeded(seed, 201);
    const auto spread = [&rng](double e) { return 1.0 + e * (2.0 * rng.unit() - 1.0); };
    Odometry o;
    o.wheel_l = spread(spec.wheel_diameter_error);
    o.wheel_r = spread(spec.wheel_diameter_error);
    o.gyro_cw = spread(spec.gyro_scale_error);
    o.gyro_ccw = spread(spec.gyro_scale_error);
    o.gyro_drift_dps = spec.gyro_drift_dps * (2.0 * rng.unit() - 1.0);
    o.deg_per_dm_l = 180.0 / kPi / (spec.wheel_radius * o.wheel_l);
    o.deg_per_dm_r = 180.0 / kPi / (spec.wheel_radius * o.wheel_r);
    o.last_angle = heading;
    return o;
}

World::World(const Arena& arena, const RobotSpec& spec, std::uint64_t seed)
    : arena_(arena), spec_(spec), noise_(Rng::seeded(seed, 200)), far_noise_(Rng::seeded(seed, 202)), world_(std::make_unique<b2World>(b2Vec2(0, 0))),
      battery_mv_(spec.battery_start_mv) {
    odo_ = draw_odometry(spec, seed, arena.robot_heading);
    b2BodyDef ground_def;
    ground_ = world_->CreateBody(&ground_def);
    add_box(ground_, arena.hive.half_w, arena.hive.half_h, arena.hive.center, kHive, false, 0);
    const auto echo = [this](const Box& b) { echoes_.push_back({b.center, std::hypot(b.half_w, b.half_h) + 0.05}); };
    echo(arena.hive);
    for (int k = 0; k < spec.us_rays; ++k) {
        const double offset = spec.us_rays == 1 ? 0.0 : (-1.0 + 2.0 * k / (spec.us_rays - 1)) * spec.us_half_angle_deg * kPi / 180;
        rays_.push_back({offset, std::cos(offset), std::sin(offset)});
    }
    for (const Box& o : arena.obstacles) {
        add_box(ground_, o.half_w, o.half_h, o.center, o.height >= spec.us_beam_height ? kTallObstacle : kObstacle, false, 0);
        if (o.height >= spec.us_beam_height) echo(o);
    }

    for (std::size_t i = 0; i < arena.objects.size(); ++i) {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position = v2(arena.objects[i]);
        b2Body* body = world_->CreateBody(&def);
        b2CircleShape circle;
        circle.m_radius = static_cast<float>(arena.object_radius);
        b2FixtureDef fd;
        fd.shape = &circle;
        fd.density = static_cast<float>(arena.object_mass_kg / (kPi * arena.object_radius * arena.object_radius));
        fd.friction = 0.3f;
        fd.userData.pointer = kObjectBase + i;
        body->CreateFixture(&fd);
        b2FrictionJointDef drag;
        drag.Initialize(ground_, body, body->GetWorldCenter());
        drag.maxForce = static_cast<float>(arena.object_friction * body->GetMass() * kGravity);
        drag.maxTorque = static_cast<float>(arena.object_friction * body->GetMass() * kGravity * arena.object_radius);
        world_->CreateJoint(&drag);
        objects_.push_back(body);
    }

    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = v2(arena.robot_start);
    def.angle = static_cast<float>(arena.robot_heading);
    def.bullet = false;
    robot_ = world_->CreateBody(&def);
    add_box(robot_, spec.length / 2, spec.width / 2, {0, 0}, kRobot, false, spec.mass_kg / (spec.length * spec.width));
    // Touch bumpers at the front corners, beside the jaws' opening.
    const double bx = spec.length / 2 + spec.bumper_depth / 2;
    const double side = (spec.width / 2 - spec.jaws_half_width) / 2;
    const double by = spec.jaws_half_width + side;
    for (double sign : {1.0, -1.0}) add_box(robot_, spec.bumper_depth / 2, side, {bx, sign * by}, kBumper, false, 0);
    bumper_contacts_.world = this;
    world_->SetContactListener(&bumper_contacts_);
}

void World::BumperForce::PostSolve(b2Contact* contact, const b2ContactImpulse* imp) {
    const b2Fixture* a = contact->GetFixtureA();
    const b2Fixture* b = contact->GetFixtureB();
    if (kind_of(b) == kBumper) std::swap(a, b);
    if (kind_of(a) != kBumper || kind_of(b) == kRobot || kind_of(b) == kBumper) return;
    if (world->held_ >= 0 && kind_of(b) == kObjectBase + static_cast<std::uintptr_t>(world->held_)) return;
    for (int i = 0; i < imp->count; ++i) impulse += imp->normalImpulses[i];
}

Pose World::pose() const {
    const b2Vec2 p = robot_->GetPosition();
    return {p.x, p.y, robot_->GetAngle()};
}

Vec World::object(std::size_t i) const {
    const b2Vec2 p = objects_[i]->GetPosition();
    return {p.x, p.y};
}

Vec World::to_world(double bx, double by) const {
    const b2Vec2 p = robot_->GetWorldPoint(b2Vec2(static_cast<float>(bx), static_cast<float>(by)));
    return {p.x, p.y};
}

bool World::in_jaws(Vec p) const {
    const b2Vec2 local = robot_->GetLocalPoint(v2(p));
    const double front = spec_.length / 2;
    return local.x >= front - 0.05 && local.x <= front + spec_.jaws_depth && std::abs(local.y) <= spec_.jaws_half_width;
}

double World::floor_light_at(Vec p) const {
    const double signed_d = line_distance(arena_, p);
    const double d = std::abs(signed_d);
    const double t = std::clamp((d - arena_.line_width / 2) / (2 * kBlend) + 0.5, 0.0, 1.0);
    const double beyond = signed_d > 0 ? arena_.outside_light : kWhite; // the floor past the line
    return arena_.line_light + (beyond - arena_.line_light) * t;
}

bool World::escaped() const {
    // Wholly outside: the body no longer overlaps the area the line's outer edge encloses.
    const float half_w = static_cast<float>(arena_.width / 2 + arena_.line_width / 2);
    const float half_h = static_cast<float>(arena_.height / 2 + arena_.line_width / 2);
    const b2Vec2 c = robot_->GetPosition();
    if (std::abs(c.x) < half_w && std::abs(c.y) < half_h) return false; // centre inside: it overlaps (no GJK)
    b2PolygonShape area;
    area.SetAsBox(half_w, half_h);
    const b2Shape* body = robot_->GetFixtureList()->GetShape();
    for (const b2Fixture* f = robot_->GetFixtureList(); f; f = f->GetNext())
        if (kind_of(f) == kRobot) body = f->GetShape();
    b2Transform origin;
    origin.SetIdentity();
    return !b2TestOverlap(&area, 0, body, 0, origin, robot_->GetTransform());
}

void World::drive(double dt) {
    const double lag = 1.0 - std::exp(-dt / spec_.motor_tau_s);
    wheel_l_ += (target_l_ - wheel_l_) * lag;
    wheel_r_ += (target_r_ - wheel_r_) * lag;
    const double v = (wheel_l_ + wheel_r_) / 2;
    const double w = (wheel_r_ - wheel_l_) / spec_.track;
    const b2Vec2 fwd = robot_->GetWorldVector(b2Vec2(1, 0));
    const b2Vec2 left = robot_->GetWorldVector(b2Vec2(0, 1));
    const b2Vec2 vel = robot_->GetLinearVelocity();
    const double m = robot_->GetMass();
    // Wheels push along the heading and hold sideways, up to the traction limit.
    const double limit = spec_.max_traction_n * 10.0 * dt; // N = 10 kg dm/s^2
    const double jf = std::clamp(m * (v - b2Dot(vel, fwd)), -limit, limit);
    const double jl = std::clamp(-m * b2Dot(vel, left), -limit, limit);
    robot_->ApplyLinearImpulseToCenter(static_cast<float>(jf) * fwd + static_cast<float>(jl) * left, true);
    robot_->ApplyAngularImpulse(static_cast<float>(robot_->GetInertia() * (w - robot_->GetAngularVelocity())), true);
}

void World::step(double dt, const MotorCommand& cmd) {
    const double rim = spec_.max_wheel_dps * kPi / 180.0 * spec_.wheel_radius; // dm/s at power 100
    target_l_ = std::clamp(cmd.left, -100, 100) / 100.0 * rim;
    target_r_ = std::clamp(cmd.right, -100, 100) / 100.0 * rim;
    drive(dt);

    gripper_ = std::clamp(gripper_ + std::clamp(cmd.gripper, -100, 100) / 50.0 * dt / spec_.gripper_close_s, 0.0, 1.0);
    if (gripper_ >= 1.0 && grip_ == nullptr) {
        for (std::size_t i = 0; i < objects_.size(); ++i) {
            if (!in_jaws(object(i))) continue;
            b2WeldJointDef weld;
            weld.Initialize(robot_, objects_[i], objects_[i]->GetWorldCenter());
            grip_ = world_->CreateJoint(&weld);
            held_ = static_cast<int>(i);
            break;
        }
    }
    if (gripper_ < 0.5 && grip_ != nullptr) {
        world_->DestroyJoint(grip_);
        grip_ = nullptr;
        held_ = -1;
    }
    const double load = (std::abs(cmd.left) + std::abs(cmd.right)) / 200.0 + std::abs(cmd.gripper) / 400.0;
    battery_mv_ -= spec_.battery_drain_mv_s * load * dt;
    bumper_contacts_.impulse = 0;
    world_->Step(static_cast<float>(dt), 8, 3);
    bumper_force_n_ = bumper_contacts_.impulse / dt / 10.0; // kg dm/s^2 -> N
    time_s_ += dt;
    count_odometry(dt);
}

void World::count_odometry(double dt) {
    // A tachometer counts the wheel's own turn: its rim speed (slipping or not)
    // over its true radius. The nominal radius drives the rim (the body's motion
    // is the same as without the error); the controller's estimate, which
    // assumes the nominal one, is then off by the diameter error.
    constexpr double kDeg = 180.0 / kPi;
    odo_.tacho_l_deg += wheel_l_ * dt * odo_.deg_per_dm_l;
    odo_.tacho_r_deg += wheel_r_ * dt * odo_.deg_per_dm_r;
    // The gyro counts the body's true turn (counter-clockwise positive here,
    // clockwise on the EV3's), scaled by sense, plus its drift.
    const double angle = robot_->GetAngle();
    const double turned = (angle - odo_.last_angle) * kDeg;
    odo_.last_angle = angle;
    odo_.gyro_deg += -turned * (turned < 0 ? odo_.gyro_cw : odo_.gyro_ccw) + odo_.gyro_drift_dps * dt;
}

bool World::might_echo(Vec from, double dx, double dy, double length) const {
    for (const Echo& e : echoes_) {
        const double along = std::clamp((e.centre.x - from.x) * dx + (e.centre.y - from.y) * dy, 0.0, length);
        const double ox = e.centre.x - (from.x + along * dx), oy = e.centre.y - (from.y + along * dy);
        if (ox * ox + oy * oy <= e.radius * e.radius) return true;
    }
    return false;
}

Readings World::sense() {
    Readings r;
    r.floor_light = std::clamp(floor_light_at(to_world(spec_.floor_sensor_x, spec_.floor_sensor_y)) + gaussian(noise_, spec_.light_noise), 0.0, 100.0);
    r.far_floor_light = std::clamp(floor_light_at(to_world(spec_.far_sensor_x, spec_.far_sensor_y)) + gaussian(far_noise_, spec_.light_noise), 0.0, 100.0);
    // Motor positions are whole counts (one a degree).
    r.left_deg = std::floor(odo_.tacho_l_deg);
    r.right_deg = std::floor(odo_.tacho_r_deg);

    bool seen = false;
    for (std::size_t i = 0; i < objects_.size() && !seen; ++i) seen = in_jaws(object(i));
    r.gripper_light = std::clamp((seen ? 80.0 : 10.0) + gaussian(noise_, spec_.light_noise), 0.0, 100.0);

    // Behind the mux: read when its driver polls them, the last read between.
    if (spec_.mux_period_s <= 0 || time_s_ + 1e-9 >= mux_next_s_) {
        mux_.ultrasonic_cm = ultrasonic_cm();
        mux_.touch = bumper_force_n_ >= spec_.touch_force_n;
        mux_.gyro_deg = std::round(odo_.gyro_deg); // GYRO-ANG reports whole degrees
        mux_next_s_ = time_s_ + spec_.mux_period_s;
    }
    r.ultrasonic_cm = mux_.ultrasonic_cm;
    r.touch = mux_.touch;
    r.gyro_deg = mux_.gyro_deg;
    r.battery_mv = std::max(battery_mv_, 0.0);
    return r;
}

double World::ultrasonic_cm() {
    const Vec eye = to_world(spec_.length / 2, 0);
    const double range = 25.5; // 255 cm
    double nearest = 1.0;
    const double heading = robot_->GetAngle();
    const double ch = std::cos(heading), sh = std::sin(heading);
    for (const Ray& ray_dir : rays_) {
        // The cull needs the direction only to well within its 5 mm margin: the
        // rotated one; a ray that is cast gets its own cos and sin, as always.
        if (!might_echo(eye, ch * ray_dir.c - sh * ray_dir.s, sh * ray_dir.c + ch * ray_dir.s, range)) continue;
        const double a = heading + ray_dir.offset;
        const double dx = std::cos(a), dy = std::sin(a);
        const float fraction = sonar_fraction(ground_, v2(eye), v2({eye.x + range * dx, eye.y + range * dy}));
        nearest = std::min(nearest, static_cast<double>(fraction));
    }
    return nearest >= 1.0 ? 255.0 : std::clamp(nearest * range * 10.0 + gaussian(noise_, spec_.us_noise_cm), 0.0, 255.0);
}

} // namespace forager::sim
