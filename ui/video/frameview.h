#pragma once

#include <QImage>
#include <QString>
#include <QWidget>

namespace failurespot {

// Paints one frame scaled to fit with its aspect ratio, and a centred text over it (the
// "no frames" placeholder or a decoding error), and a caption in the top-left corner (the
// camera's name when there are several).
class FrameView : public QWidget
{
    Q_OBJECT

public:
    explicit FrameView(QWidget *parent = nullptr);

    void setImage(int frame, const QImage &image);
    void clearImage();
    int displayedFrame() const { return m_frame; }
    const QImage &image() const { return m_image; }

    void setOverlayText(const QString &text);
    QString overlayText() const { return m_overlay; }

    void setCaption(const QString &caption);
    QString caption() const { return m_caption; }

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

Q_SIGNALS:
    // Emitted once per newly shown frame, from the paint that first puts it on screen.
    void framePainted(int frame);
    void clicked();

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;

private:
    QImage m_image;
    int m_frame = -1;
    int m_paintedFrame = -1;
    QString m_overlay;
    QString m_caption;
};

} // namespace failurespot
