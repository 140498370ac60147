#pragma once
// LengthSpinBox: a length in the guide's unit, shown and typed in
// significant digits. Scans come in any unit: a unit-size scan's ℓ = 0.00046
// and a millimetre design's 25 must both show as what they are and both be
// typeable, which a fixed count of decimals cannot do (4 rounded the first to
// 0.0005).

#include <QDoubleSpinBox>
#include <QLocale>

namespace wm::ui {

class LengthSpinBox : public QDoubleSpinBox {
 public:
  explicit LengthSpinBox(QWidget* parent = nullptr) : QDoubleSpinBox(parent) {
    setDecimals(8);  // what the value keeps; the text shows 8 significant digits of it
    setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
  }
  // 8 digits: 'g' stays out of exponents (which the spin box could not read
  // back) for every value from 10⁻⁴ up to 10⁸.
  QString textFromValue(double value) const override { return locale().toString(value, 'g', 8); }
};

}  // namespace wm::ui
