#pragma once

#include <QWidget>

namespace failurespot {

// The heatmap's colour key: the diverging scale from -limit to +limit with its end and middle
// values, small enough to sit in a header row.
class ColourScaleBar : public QWidget
{
    Q_OBJECT

public:
    explicit ColourScaleBar(QWidget *parent = nullptr);

    void setLimit(double limit);
    double limit() const { return m_limit; }

    QSize sizeHint() const override;

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    double m_limit = 2.5;
};

} // namespace failurespot
