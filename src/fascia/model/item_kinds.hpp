#pragma once
/// @file
/// The kinds of a model's constraints, loads and probes (model/model.hpp). The scene's spec
/// types use the same enums, so a scene item and the model item it becomes speak one vocabulary.

namespace fascia {

/// Fix: the chosen DOF held at rest; Translate: moved by a displacement; Rotate: turned about an
/// axis through a centre (all six DOF). All ramped by the load factor or over a duration.
enum class ConstraintKind { Fix, Translate, Rotate };

/// RegionForce: a total force spread equally over the frames in a region; PointForce: a force at
/// a material point; Pressure: a dead pressure on a surface; BodyForce: a force per unit volume.
enum class LoadKind { RegionForce, PointForce, Pressure, BodyForce };

/// Point: the displacement of a material point; Frame: the motion of the frame nearest a point.
enum class ProbeKind { Point, Frame };

}  // namespace fascia
