// FormGrid: a panel's two-column form whose wrapped labels always show
// every line, in a dock's scroll area, after their text changed under a
// laid-out panel (QFormLayout kept the old rows: the Properties dock's
// Guide row showed two of its five lines).

#include <QApplication>
#include <QCheckBox>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QtTest>

#include "ui/panels/form_grid.h"

using namespace wm::ui;

namespace {
// A panel as the docks host them (MainWindow's dock helper): in a resizable
// scroll area, laid out and shown before the guide's text changes; the
// net's row, whose text does not change, was cut too.
struct Panel {
  QScrollArea scroll;
  QWidget* panel = new QWidget;
  FormGrid* form = new FormGrid(panel);
  QLabel* net = new QLabel(QStringLiteral("net 1: ℓ = 0.002 mm, 37784 vertices\n(not the ℓ above: the optimizer keeps the net's)"));
  QLabel* guide = new QLabel(QStringLiteral("none"));
  QCheckBox* flag = new QCheckBox(QStringLiteral("stop at γmax"));
  QLabel* firstLabel = nullptr;
  QLabel* lastLabel = nullptr;
  Panel(int width, int height) {
    net->setWordWrap(true);
    guide->setWordWrap(true);
    firstLabel = form->addRow(QStringLiteral("Edge length"), new QSpinBox);
    form->addRow(QStringLiteral("Current net"), net);
    form->addRow(QString(), flag);
    form->addRow(QStringLiteral("Relaxed tools: γmax +"), new QSpinBox);
    lastLabel = form->addRow(QStringLiteral("Guide"), guide);
    scroll.setWidgetResizable(true);
    scroll.setWidget(panel);
    scroll.resize(width, height);
    scroll.show();
  }
};

void settle() {
  for (int k = 0; k < 10; ++k) QCoreApplication::processEvents();
}

QString whole(const QLabel* l) {
  return QString("%1 px high, %2 needed at %3 px").arg(l->height()).arg(l->heightForWidth(l->width())).arg(l->width());
}
}  // namespace

class TestFormGrid : public QObject {
  Q_OBJECT
 private slots:
  void aWrappedLabelShowsEveryLineAfterItsTextChanged() {
    for (const int width : {250, 300, 400}) {
      Panel p(width, 150);  // shorter than the panel: it scrolls
      QVERIFY(QTest::qWaitForWindowExposed(&p.scroll));
      settle();
      // A path is one long word: it breaks anywhere, over several lines.
      // Shown, then a short text (another guide), then the long one again.
      const QString femur = QStringLiteral("/work/shared/meshes/femur.off\n3897 vertices, 7798 faces, diagonal 1.1283 mm");
      p.guide->setText(femur);
      settle();
      p.guide->setText(QStringLiteral("example:cap"));
      settle();
      p.guide->setText(femur);
      settle();
      for (const QLabel* l : {p.guide, p.net}) {
        QVERIFY2(l->height() >= l->heightForWidth(l->width()), qPrintable(whole(l)));
        QVERIFY(l->heightForWidth(l->width()) > 2 * l->fontMetrics().height());  // the case is a real one
      }
      // Narrower, then wider again: the rows follow.
      for (const int w : {width - 60, width + 100}) {
        p.scroll.resize(w, 150);
        settle();
        for (const QLabel* l : {p.guide, p.net}) QVERIFY2(l->height() >= l->heightForWidth(l->width()), qPrintable(whole(l)));
      }
    }
  }

  // As QFormLayout's: the rows sit at the top of a tall panel, a label
  // beside its field, and a row without a label spans both columns.
  void theRowsAreAFormsRows() {
    Panel p(400, 900);
    QVERIFY(QTest::qWaitForWindowExposed(&p.scroll));
    p.guide->setText(QStringLiteral("a short line"));
    settle();
    QVERIFY2(p.lastLabel->geometry().bottom() < 300, qPrintable(QString::number(p.lastLabel->geometry().bottom())));
    QVERIFY(p.firstLabel->geometry().right() < p.net->geometry().left());
    QCOMPARE(p.flag->geometry().left(), p.firstLabel->geometry().left());
    QVERIFY(p.lastLabel->geometry().top() <= p.guide->geometry().top() + 1);  // at its field's first line
    QCOMPARE(p.form->rowCount(), 6);  // five rows and the stretch below them
  }

  // The Optimizer dock rebuilds its backend's options: clear() deletes the
  // rows' widgets (as QFormLayout::removeRow did) and the next rows start
  // at the top again. A long label wraps instead of widening the dock.
  void clearedRowsAreGoneAndNewOnesStartAtTheTop() {
    Panel p(300, 400);
    QVERIFY(QTest::qWaitForWindowExposed(&p.scroll));
    QPointer<QLabel> net = p.net;
    QPointer<QCheckBox> flag = p.flag;
    p.form->clear();
    QVERIFY(net.isNull() && flag.isNull());
    QCOMPARE(p.form->count(), 0);
    auto* button = new QPushButton(QStringLiteral("Pick"));
    auto* spin = new QSpinBox;
    p.form->addRow(button, new QPushButton(QStringLiteral("Add")));
    QLabel* longLabel = p.form->addRow(QStringLiteral("Newton: largest factor (10⁶ entries), a label longer than the dock"), spin);
    settle();
    QVERIFY2(button->geometry().top() < 30, qPrintable(QString::number(button->geometry().top())));
    QVERIFY(spin->geometry().top() > button->geometry().bottom());
    QVERIFY(longLabel->wordWrap());
    QVERIFY2(p.panel->width() <= p.scroll.viewport()->width(), qPrintable(QString("%1 > %2").arg(p.panel->width()).arg(p.scroll.viewport()->width())));
  }
};

QTEST_MAIN(TestFormGrid)
#include "test_form_grid.moc"
