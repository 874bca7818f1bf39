#pragma once
// A Subject in one line, for the anthropometry and driver tests.

#include <string>

#include "anthropometry/subject.h"

namespace ridersim::anthropometry::test {

inline Subject makeSubject(double height, double mass, const std::string& table,
                           Sex sex = Sex::Male) {
  Subject s;
  s.height = height;
  s.mass = mass;
  s.sex = sex;
  s.table = table;
  return s;
}

}  // namespace ridersim::anthropometry::test
