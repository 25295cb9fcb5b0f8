# poplar::garden: the garden world (scenario, garden MDP, Box2D world, flight controller, wind, physics executor).
# Box2D is private to this target.
find_package(box2d REQUIRED)
poplar_module(garden
    PUBLIC_DEPS poplar::model poplar::automata poplar::product poplar::rollout poplar::base
    PRIVATE_DEPS box2d::box2d yaml-cpp)
