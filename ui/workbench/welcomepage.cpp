#include "welcomepage.h"

#include <QDir>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace failurespot {

WelcomePage::WelcomePage(QWidget *parent) : QWidget(parent), m_recent(new QListWidget(this))
{
    auto *text = new QLabel(this);
    text->setWordWrap(true);
    text->setTextFormat(Qt::RichText);
    text->setText(tr(
        "<h2>FailureSpot Workbench</h2>"
        "<p>Find <i>when</i> a robot policy starts to fail. Open a rollout file (FailureSpot HDF5, "
        "robomimic/LIBERO HDF5) or the pi0 LIBERO-10 folder; labels are kept in a database next to it.</p>"
        "<ol><li>If the dataset has no model yet, a detector is pretrained on weak labels from the "
        "policy's own actions (in the background; the video works meanwhile).</li>"
        "<li>The queue lists trajectories by the detector's uncertainty. Watch the video and the score "
        "curve, choose the outcome (<b>1</b> clean, <b>2</b> recovered, <b>3</b> failure) and mark the "
        "failure onset with <b>D</b> (or accept the detector's with <b>A</b>) and a recovery with <b>R</b>.</li>"
        "<li><b>Enter</b> goes to the next trajectory. Every change is saved at once; <b>Ctrl+Z</b> undoes.</li>"
        "<li>After every few labels the detector retrains and the queue re-ranks.</li></ol>"
        "<p>You can also drop a file onto this window. F1 lists every shortcut.</p>"));
    auto *openFile = new QPushButton(tr("Open rollout file…"), this);
    auto *openFolder = new QPushButton(tr("Open folder…"), this);
    connect(openFile, &QPushButton::clicked, this, &WelcomePage::openFileRequested);
    connect(openFolder, &QPushButton::clicked, this, &WelcomePage::openFolderRequested);
    connect(m_recent, &QListWidget::itemActivated, this, [this](QListWidgetItem *item) {
        Q_EMIT recentFileChosen(item->data(Qt::UserRole).toString());
    });
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(openFile);
    buttons->addWidget(openFolder);
    buttons->addStretch(1);
    auto *column = new QVBoxLayout;
    column->addWidget(text);
    column->addLayout(buttons);
    column->addWidget(new QLabel(tr("Recent"), this));
    column->addWidget(m_recent, 1);
    auto *outer = new QHBoxLayout(this);
    outer->addStretch(1);
    outer->addLayout(column, 3);
    outer->addStretch(1);
}

void WelcomePage::setRecentFiles(const QStringList &paths)
{
    m_recent->clear();
    for (const QString &path : paths) {
        auto *item = new QListWidgetItem(QDir::toNativeSeparators(path), m_recent);
        item->setData(Qt::UserRole, path);
    }
}

} // namespace failurespot
