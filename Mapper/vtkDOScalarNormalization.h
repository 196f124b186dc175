/**
 * @class vtkDOScalarNormalization
 * @brief Maps scalars to [0, 1] over their range, without overflow.
 *
 * The volume texture stores normalised scalars, and the tables, the
 * empty-space grid and the extinction volume are indexed by the same
 * normalised value. Computed on halves, (v/2 - lo/2) / (hi/2 - lo/2), so even
 * the whole range of double, whose width overflows, maps correctly. A constant
 * volume normalises over [lo, lo + 1].
 */

#ifndef vtkDOScalarNormalization_h
#define vtkDOScalarNormalization_h

#include <algorithm> // for std::min

class vtkDOScalarNormalization
{
public:
  vtkDOScalarNormalization(const double range[2])
    : HalfLow(0.5 * range[0])
    , HalfSpan(range[1] > range[0] ? 0.5 * range[1] - 0.5 * range[0] : 0.5)
  {
  }

  /// v mapped to [0, 1] (not clamped; NaN stays NaN).
  double operator()(double v) const { return (0.5 * v - this->HalfLow) / this->HalfSpan; }

  /// The value that normalises to t.
  double Value(double t) const { return 2.0 * (this->HalfLow + t * this->HalfSpan); }

  /// Whether hi - lo is finite, so plain arithmetic on the range is safe.
  bool HasFiniteWidth() const { return 2.0 * this->HalfSpan < 1.7e308; }

private:
  double HalfLow;
  double HalfSpan;
};

#endif
