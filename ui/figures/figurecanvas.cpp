#include "figurecanvas.h"

#include "figures.h"

#include <QApplication>
#include <QChart>
#include <QDir>
#include <QFileInfo>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QImage>
#include <QLegend>
#include <QLineSeries>
#include <QPainter>
#include <QSaveFile>
#include <QThread>
#include <QValueAxis>

#include <array>
#include <cmath>

namespace failurespot {

bool ensureFigureApplication()
{
    if (QCoreApplication *app = QCoreApplication::instance())
        return qobject_cast<QApplication *>(app) != nullptr;
    // Rendering a figure never needs a display; without this a CLI on a headless machine would
    // abort inside the xcb plugin.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "failurespot-figures";
    static char *argv[] = {name, nullptr};
    // Deliberately never deleted: destroying a QApplication during static destruction races
    // Qt's own global teardown, and the process is about to end anyway.
    new QApplication(argc, argv);
    return true;
}

QSize scoreCurvesFigureSize(int curveCount)
{
    const int rows = std::max(1, (curveCount + 1) / 2);
    return {kFigureSize.width(), 420 * rows + figurecanvas::kScoreLegendHeight};
}

namespace figurecanvas {

QFont font(Text role)
{
    QFont f(QStringLiteral("DejaVu Sans"));
    switch (role) {
    case Text::Title: f.setPixelSize(26); f.setBold(true); break;
    case Text::AxisTitle: f.setPixelSize(22); break;
    case Text::Tick: f.setPixelSize(19); break;
    case Text::Legend: f.setPixelSize(20); break;
    case Text::CellValue: f.setPixelSize(22); f.setBold(true); break;
    }
    return f;
}

QColor methodColor(int index)
{
    // Ten distinct colours, so a table's nine methods never share one (blue is kept for the
    // ground-truth line).
    static const std::array<QColor, 10> palette{
        QColor(0xd6, 0x27, 0x28), QColor(0xff, 0x7f, 0x0e), QColor(0x2c, 0xa0, 0x2c),
        QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b), QColor(0xe3, 0x77, 0xc2),
        QColor(0x7f, 0x7f, 0x7f), QColor(0x17, 0xbe, 0xcf), QColor(0xbc, 0xbd, 0x22),
        QColor(0x00, 0x00, 0x00)};
    return palette[static_cast<std::size_t>(index) % palette.size()];
}

bool fail(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return false;
}

bool prepare(QString *error)
{
    if (!ensureFigureApplication())
        return fail(error, QStringLiteral("figures need a QApplication; another kind of "
                                          "application already exists"));
    if (QThread::currentThread() != QCoreApplication::instance()->thread())
        return fail(error, QStringLiteral("figures must be rendered on the application thread"));
    return true;
}

QChart *newChart(const QString &title)
{
    auto *chart = new QChart;
    chart->setTheme(QChart::ChartThemeLight);
    chart->setAnimationOptions(QChart::NoAnimation);
    chart->setBackgroundRoundness(0);
    chart->setBackgroundBrush(Qt::white);
    chart->setBackgroundPen(Qt::NoPen);
    chart->setDropShadowEnabled(false);
    chart->setTitle(title);
    chart->setTitleFont(font(Text::Title));
    chart->setTitleBrush(Qt::black);
    chart->setMargins(QMargins(8, 8, 16, 8));
    return chart;
}

void styleAxis(QAbstractAxis *axis, const QString &title)
{
    axis->setTitleText(title);
    axis->setTitleFont(font(Text::AxisTitle));
    axis->setTitleBrush(Qt::black);
    axis->setLabelsFont(font(Text::Tick));
    axis->setLabelsColor(Qt::black);
    axis->setLinePen(QPen(QColor(0x40, 0x40, 0x40), 1.5));
    axis->setGridLinePen(QPen(QColor(0xe0, 0xe0, 0xe0), 1));
}

QValueAxis *newValueAxis(const QString &title, double min, double max, const QString &format,
                         int tickCount)
{
    auto *axis = new QValueAxis;
    styleAxis(axis, title);
    axis->setRange(min, max);
    axis->setLabelFormat(format);
    axis->setTickCount(tickCount);
    axis->setMinorTickCount(0);
    return axis;
}

void attach(QChart *chart, QAbstractSeries *series, QAbstractAxis *x, QAbstractAxis *y)
{
    chart->addSeries(series);
    series->attachAxis(x);
    series->attachAxis(y);
}

QLineSeries *newVerticalLine(const QString &name, double x, double y0, double y1,
                             const QPen &pen)
{
    auto *line = new QLineSeries;
    line->setName(name);
    line->setPen(pen);
    line->replace(QList<QPointF>{{x, y0}, {x, y1}});
    return line;
}

void styleLegend(QChart *chart)
{
    QLegend *legend = chart->legend();
    legend->setVisible(true);
    // On the right: with nine methods a bottom legend elides their names.
    legend->setAlignment(Qt::AlignRight);
    legend->setFont(font(Text::Legend));
    legend->setLabelColor(Qt::black);
    legend->setMarkerShape(QLegend::MarkerShapeFromSeries);
    legend->setBackgroundVisible(false);
}

void layOut(QGraphicsScene &scene, QChart *chart, const QRectF &geometry)
{
    if (!chart->scene())
        scene.addItem(chart);
    chart->setGeometry(geometry);
    // The chart normally lays itself out on a posted LayoutRequest; deliver it now instead.
    QCoreApplication::sendPostedEvents();
    chart->layout()->activate();
}

bool saveScene(QGraphicsScene &scene, const QSizeF &logicalSize, const QString &pngPath,
               QString *error)
{
    QImage image((logicalSize * kFigurePixelRatio).toSize(), QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    image.setDevicePixelRatio(kFigurePixelRatio);
    // 200 dpi at ratio 2 means the logical canvas is 96 dpi, the size viewers expect.
    const int dotsPerMeter = qRound(96.0 * kFigurePixelRatio / 0.0254);
    image.setDotsPerMeterX(dotsPerMeter);
    image.setDotsPerMeterY(dotsPerMeter);
    {
        QPainter painter(&image);
        painter.setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing
                               | QPainter::SmoothPixmapTransform);
        const QRectF area(QPointF(0, 0), logicalSize);
        scene.render(&painter, area, area);
    }
    const QFileInfo info(pngPath);
    if (!QDir().mkpath(info.absolutePath()))
        return fail(error, QStringLiteral("cannot create folder %1").arg(info.absolutePath()));
    // QSaveFile: a failed or interrupted write must not leave a truncated PNG for the paper.
    QSaveFile file(pngPath);
    if (!file.open(QIODevice::WriteOnly))
        return fail(error, QStringLiteral("cannot write %1: %2").arg(pngPath, file.errorString()));
    if (!image.convertToFormat(QImage::Format_RGB32).save(&file, "PNG")) {
        file.cancelWriting();
        return fail(error, QStringLiteral("cannot encode PNG %1").arg(pngPath));
    }
    if (!file.commit())
        return fail(error, QStringLiteral("cannot write %1: %2").arg(pngPath, file.errorString()));
    return true;
}

bool allFinite(const std::vector<double> &values)
{
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

} // namespace figurecanvas
} // namespace failurespot
