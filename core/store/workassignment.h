#pragma once

#include "annotation.h"

#include <QDateTime>
#include <QString>
#include <QStringList>

#include <vector>

namespace failurespot {

// Team mode: who works on which trajectory (leases), and which trajectories two annotators label
// on purpose so their agreement can be measured. The SQL lives in claimledger.cpp; LabelStore
// exposes it (claim, release, claims, nextForAnnotator, reviewQueue).

constexpr int kDefaultLeaseSeconds = 600;
constexpr double kDefaultAgreementFraction = 0.10;

// A live lease: `annotator` works on `trajectory` until `expires` (UTC) unless they renew it.
struct Claim
{
    QString trajectory;
    QString annotator;
    QDateTime claimed;
    QDateTime expires;
};

struct ClaimResult
{
    bool granted = false;
    QString trajectory;
    QDateTime until;              // granted: the end of this annotator's lease
    QDateTime since;              // granted: when the lease began (kept across renewals)
    int capacity = 1;             // annotators allowed at once: 1, or 2 in the agreement overlap
    std::vector<Claim> others;    // live leases of other annotators on the trajectory
    QStringList finishedBy;       // other annotators whose finished label takes a place

    // Refused: who holds it and until when (the lease that ends first); empty when the places
    // are taken by finished labels only.
    QString heldBy() const { return others.empty() ? QString() : others.front().annotator; }
    QDateTime heldUntil() const { return others.empty() ? QDateTime() : others.front().expires; }
};

// A finished label takes one of a trajectory's places; skipped and unclear ones leave it open.
bool isFinished(AnnotationStatus status);

// Whether `trajectoryKey` is in the agreement overlap for `fraction`: the key's UTF-8 bytes
// hashed with 64-bit FNV-1a, mixed with the splitmix64 finalizer, the top 53 bits read as a
// number in [0, 1) and compared with the fraction. Fixed and seedless, so every client (and any
// script) agrees without coordination; the same key is in the overlap for every larger fraction.
bool inAgreementOverlap(const QString &trajectoryKey, double fraction);

// One entry of a reviewer's queue.
struct ReviewItem
{
    QString trajectory;
    bool needsReview = false;         // some annotator flagged it "needs review"
    bool outcomeDiffers = false;      // two finished labels name different outcomes
    int tDevGap = -1;                 // largest |t_dev difference| between finished labels, -1 = none
    std::vector<Annotation> labels;   // every annotator's label of it

    bool disagreement() const { return outcomeDiffers || tDevGap > kDisagreementFrames; }
    static constexpr int kDisagreementFrames = 5;
};

// The reviewer's order over `annotations` (of one dataset, grouped by trajectory in dataset
// order, as LabelStore::annotations returns them): only trajectories flagged "needs review" or
// where two annotators disagree; flagged ones first, then outcome disagreements, then by the
// t_dev gap, largest first; ties keep dataset order.
std::vector<ReviewItem> reviewOrder(const std::vector<Annotation> &annotations);

} // namespace failurespot
