#pragma once

#include <Eigen/Core>
#include <QString>

#include <map>
#include <vector>

namespace failurespot {

// Per-timestep scores as `failurespot-cli score` writes them: `trajectory,t,score,p` (the
// `score` column, or `p` in files without one), t = 0..T-1 per trajectory (any row order). Throws DataError naming the file, the row and the field.
std::map<QString, Eigen::VectorXf> readScoreTable(const QString &path);
void writeScoreTable(const QString &path, const std::map<QString, Eigen::VectorXf> &scores);

// Trajectory labels: `trajectory,task,success,t_dev,t_rec` (success 0/1 or true/false; empty
// t_dev / t_rec = none).
struct LabelRow
{
    QString trajectory;
    int task = -1;
    bool success = false;
    int tDev = -1;
    int tRec = -1;
};
std::vector<LabelRow> readLabelTable(const QString &path);

// A comma-separated list of trajectory keys, or @FILE with one key per line.
QStringList readIdList(const QString &spec);

} // namespace failurespot

#include "eval/metrics.h"

namespace failurespot {

// Pairs each label row with its scores (per-timestep labels from t_dev / t_rec as the method
// defines them). A labeled trajectory without scores is an error naming it.
std::vector<EvaluatedTrajectory> joinScoresAndLabels(const std::map<QString, Eigen::VectorXf> &scores,
                                                     const std::vector<LabelRow> &labels, const QString &scoresPath);

} // namespace failurespot
