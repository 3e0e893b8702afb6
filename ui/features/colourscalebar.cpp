#include "colourscalebar.h"

#include "featurecolours.h"

#include <QLinearGradient>
#include <QPainter>

namespace failurespot {

namespace {

constexpr int kBarWidth = 64;
constexpr int kStops = 10;

QString endLabel(double v)
{
    return QString::asprintf("%+gσ", v).replace(u'-', QChar(0x2212));
}

} // namespace

ColourScaleBar::ColourScaleBar(QWidget *parent)
    : QWidget(parent)
{
    setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
    setToolTip(tr("Heatmap colours: standard deviations from the dataset's mean"));
}

void ColourScaleBar::setLimit(double limit)
{
    m_limit = limit;
    updateGeometry();
    update();
}

QSize ColourScaleBar::sizeHint() const
{
    const QFontMetrics fm(font());
    return {fm.horizontalAdvance(endLabel(-m_limit)) + fm.horizontalAdvance(endLabel(m_limit)) + kBarWidth + 12, fm.height() + 2};
}

void ColourScaleBar::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    const QFontMetrics fm(font());
    const QString low = endLabel(-m_limit), high = endLabel(m_limit);
    const int lowWidth = fm.horizontalAdvance(low);
    const QRect bar(lowWidth + 6, 3, kBarWidth, height() - 6);
    QLinearGradient gradient(bar.topLeft(), bar.topRight());
    for (int i = 0; i <= kStops; ++i) {
        const double f = double(i) / kStops;
        gradient.setColorAt(f, featurecolours::diverging((2.0 * f - 1.0) * m_limit, m_limit));
    }
    painter.fillRect(bar, gradient);
    painter.setPen(palette().color(QPalette::Mid));
    painter.drawRect(bar.adjusted(0, 0, -1, -1));
    painter.setPen(palette().color(QPalette::WindowText));
    painter.drawText(QRect(0, 0, lowWidth, height()), Qt::AlignVCenter | Qt::AlignRight, low);
    painter.drawText(QRect(bar.right() + 6, 0, width() - bar.right() - 6, height()), Qt::AlignVCenter | Qt::AlignLeft, high);
}

} // namespace failurespot
