#include "featuresbinding.h"

#include "featuresalignment.h"
#include "workbenchcontroller.h"
#include "workbenchsession.h"
#include "workbenchwindow.h"

#include "actionregistry.h"
#include "featureoverviewloader.h"
#include "featurespanel.h"
#include "scorechartview.h"
#include "scorepanel.h"
#include "workbenchactions.h"

#include "data/rolloutdataset.h"

#include <QAction>

namespace failurespot {

void bindFeaturesView(WorkbenchWindow &window)
{
    WorkbenchController *c = window.controller();
    FeaturesPanel *features = window.featuresPanel();
    ScorePanel *score = window.scorePanel();
    FeatureOverviewLoader *loader = c->featureOverviews();
    QAction *toggle = window.actions()->action(actions::viewFeatures);

    QObject::connect(toggle, &QAction::toggled, &window, [&window](bool on) { window.setFeaturesViewShown(on); });
    QObject::connect(window.actions()->action(actions::viewNextSignal), &QAction::triggered, features, &FeaturesPanel::nextSignal);
    QObject::connect(c, &WorkbenchController::opened, &window, [&window, c, features, loader, toggle] {
        const std::shared_ptr<const RolloutDataset> dataset = c->session()->dataset();
        // The previous dataset's fit, if one is still running, is not this dataset's.
        loader->clear();
        features->setFeatureSource(dataset->info().featureFields);
        features->setLoading(0, dataset->size());
        // Where the video would be when the file has none; on request (View menu) beside it.
        const bool noVideo = dataset->info().cameraNames.isEmpty();
        if (toggle->isChecked() == noVideo)
            window.setFeaturesViewShown(noVideo);
        else
            toggle->setChecked(noVideo);
    });
    QObject::connect(loader, &FeatureOverviewLoader::progress, features, [features](int done, int total) {
        features->setLoading(done, total);
    });
    QObject::connect(loader, &FeatureOverviewLoader::ready, features, &FeaturesPanel::setOverview);
    QObject::connect(loader, &FeatureOverviewLoader::failed, features, &FeaturesPanel::setFailed);

    QObject::connect(c, &WorkbenchController::trajectoryShown, features, &FeaturesPanel::showTrajectory);
    QObject::connect(c, &WorkbenchController::playheadMoved, features, &FeaturesPanel::setPlayhead);
    QObject::connect(score, &ScorePanel::visibleRangeChanged, features, &FeaturesPanel::setVisibleRange);
    // The chart owns zoom and pan; the features view asks it, so both always show one range.
    QObject::connect(features, &FeaturesPanel::seekRequested, c, &WorkbenchController::seekTimestamp);
    QObject::connect(features, &FeaturesPanel::zoomRequested, score,
                     [score](double anchor, double factor) { score->chartView()->zoomAround(anchor, factor); });
    QObject::connect(features, &FeaturesPanel::panRequested, score, [score](double by) { score->chartView()->panBy(by); });
    QObject::connect(features, &FeaturesPanel::zoomResetRequested, score, &ScorePanel::resetZoom);
    new FeaturesAlignment(score, features, &window);
}

} // namespace failurespot
