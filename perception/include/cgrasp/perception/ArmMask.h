/// \file ArmMask.h
/// The arm seen by the camera (CONVENTIONS.md §11): the paper's overhead Kinect saw the
/// OctArm lying on the table, and nothing of the arm may become an object. Its body is
/// known from its configuration and tube radii: section i's tube is the backbone swept by
/// radius r_i with its axis r_i above the table. Every depth reading whose point lies in
/// that body grown by a margin is removed ("no reading") before detection.
#pragma once

#include "cgrasp/kinematics/Arm.h"
#include "cgrasp/kinematics/Configuration.h"
#include "cgrasp/perception/Camera.h"
#include "cgrasp/perception/Image.h"

namespace cgrasp::perception {

/// Sets to 0 every pixel of `depth` whose back-projected point is within `margin` (m) of
/// the arm's body at `q`; returns how many were removed. The body is tested as the union
/// of spheres of radius r_i + margin on the tube's axis, 5 mm apart along the backbone
/// (the swept tube itself, to well under a millimetre for these radii): each sphere is
/// projected into the image and only the pixels of its disc are tested.
int maskArm(DepthImage& depth, const CameraModel& camera, const Arm& arm, const Configuration& q,
            double margin = 0.01);

/// Draws the arm's body at `q` into `depth` as the camera sees it (the same union of
/// spheres, ray-cast): a reading is replaced where the arm is nearer than it. For
/// synthetic frames with the arm in view (`cgrasp render-depth --with-arm`).
void drawArm(DepthImage& depth, const CameraModel& camera, const Arm& arm, const Configuration& q);

}  // namespace cgrasp::perception
