#pragma once
// Scaling a segment table to a subject: the 16 segments of Table III (Head, Neck, Torso, Pelvis and
// left/right UpperArm, Forearm, Hand, Thigh, Calf, Foot) with mass, COM, principal inertia, length
// and joint centres.
//
// Rules (stated here because the tables do not split segments the way Table III does):
//  - each of our segments is made of the rows the table lists for it, stacked proximal to distal
//    along the segment's long axis; masses add, COMs average by mass, the two transverse moments
//    add with the parallel-axis theorem, the longitudinal ones add (e.g. de Leva's torso = middle
//    + upper trunk);
//  - the head + neck row is split as skeleton.yaml says (Table III's 70 % / 30 %);
//  - joint spacings and the foot's landmarks are skeleton.yaml's, fractions of stature;
//  - the segment masses are scaled to sum exactly to the body mass; SegmentSet keeps the raw sum and
//    the factor (1 for the proportional tables up to rounding, a few % for the regressions);
//  - inertias are scaled by the same factor (the radii of gyration are kept).
// For the paper's table the masses and inertias are Table III's, unscaled; the geometry is that of
// the table and stature driver-paper.yaml names.

#include <string>

#include "anthropometry/paper_table.h"
#include "anthropometry/segment_set.h"
#include "anthropometry/segment_table.h"
#include "anthropometry/skeleton.h"
#include "anthropometry/subject.h"

namespace ridersim::anthropometry {


/// The file of a table: a shipped table's name, or a path ending in .yaml. Throws InputError (with
/// "did you mean") for an unknown name.
std::string tableFile(const std::string& nameOrPath);

/// Errors for an impossible subject (see SubjectLimits); throws InputError naming the option keys
/// `heightKey` and `massKey`.
void checkSubject(const Subject& subject, const std::string& heightKey = "height",
                  const std::string& massKey = "mass");

/// Scales the subject's table (Subject::table) with the shipped skeleton.yaml. Throws InputError
/// for an impossible subject, an unknown table or sex, a bad table file, or a table giving a
/// non-positive mass or non-physical inertia for this subject; warns (SegmentSet::warnings) for a
/// subject outside the table's population. For the "paper" table, a height or mass of 0 means
/// "the paper's own"; others are ignored with a warning (the paper's driver is not scaled).
SegmentSet scale(const Subject& subject);

/// The same with a table and skeleton already loaded.
SegmentSet scale(const Subject& subject, const SegmentTable& table, const Skeleton& skeleton);
SegmentSet scale(const Subject& subject, const PaperTable& paper, const Skeleton& skeleton);

}  // namespace ridersim::anthropometry
