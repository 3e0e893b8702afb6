#include "frameview.h"

#include <QMouseEvent>
#include <QPainter>

namespace failurespot {

FrameView::FrameView(QWidget *parent)
    : QWidget(parent)
{
    // Every pixel is painted in paintEvent, so Qt need not clear the background first.
    setAttribute(Qt::WA_OpaquePaintEvent);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void FrameView::setImage(int frame, const QImage &image)
{
    if (frame == m_frame && image.cacheKey() == m_image.cacheKey())
        return;
    m_image = image;
    m_frame = frame;
    update();
}

void FrameView::clearImage()
{
    if (m_frame < 0 && m_image.isNull())
        return;
    m_image = QImage();
    m_frame = -1;
    m_paintedFrame = -1;
    update();
}

void FrameView::setOverlayText(const QString &text)
{
    if (text == m_overlay)
        return;
    m_overlay = text;
    update();
}

void FrameView::setCaption(const QString &caption)
{
    if (caption == m_caption)
        return;
    m_caption = caption;
    update();
}

void FrameView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton)
        Q_EMIT clicked();
    QWidget::mousePressEvent(event);
}

QSize FrameView::sizeHint() const
{
    return {480, 360};
}

QSize FrameView::minimumSizeHint() const
{
    return {160, 120};
}

void FrameView::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.fillRect(rect(), palette().color(QPalette::Dark));

    if (!m_image.isNull()) {
        const QSize scaled = m_image.size().scaled(size(), Qt::KeepAspectRatio);
        QRect target(QPoint(0, 0), scaled);
        target.moveCenter(rect().center());
        // Smoothing blurs small simulator frames when enlarged; it only helps when shrinking.
        painter.setRenderHint(QPainter::SmoothPixmapTransform, scaled.width() < m_image.width());
        painter.drawImage(target, m_image);
    }

    if (!m_overlay.isEmpty()) {
        const QRect area = rect().adjusted(12, 12, -12, -12);
        QRect box = painter.fontMetrics().boundingRect(area, Qt::AlignCenter | Qt::TextWordWrap, m_overlay);
        box.adjust(-8, -6, 8, 6);
        if (!m_image.isNull())
            painter.fillRect(box, QColor(0, 0, 0, 170));
        painter.setPen(m_image.isNull() ? palette().color(QPalette::BrightText) : QColor(Qt::white));
        painter.drawText(area, Qt::AlignCenter | Qt::TextWordWrap, m_overlay);
    }

    if (!m_caption.isEmpty()) {
        QRect box = painter.fontMetrics().boundingRect(m_caption).adjusted(-6, -3, 6, 3);
        box.moveTopLeft(QPoint(4, 4));
        painter.fillRect(box, QColor(0, 0, 0, 150));
        painter.setPen(QColor(Qt::white));
        painter.drawText(box, Qt::AlignCenter, m_caption);
    }

    if (m_frame >= 0 && m_frame != m_paintedFrame) {
        m_paintedFrame = m_frame;
        Q_EMIT framePainted(m_frame);
    }
}

} // namespace failurespot
