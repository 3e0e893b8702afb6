#pragma once

#include "labelstore.h"

#include <QElapsedTimer>

#include <chrono>
#include <thread>

// LabelStore::writeTransaction, shared by the files that implement the store. Private to them:
// everything else writes through the store's typed calls.

namespace failurespot {

template <typename Work>
auto LabelStore::writeTransaction(const QString &trajectory, Work &&work)
{
    QSqlDatabase db = connection();
    QElapsedTimer waited;
    waited.start();
    for (int attempt = 0;; ++attempt) {
        try {
            m_backend.beginWrite(db, m_path, trajectory);
            try {
                auto result = work(db);
                StoreBackend::commit(db, m_path, trajectory);
                return result;
            } catch (...) {
                StoreBackend::rollback(db);
                throw;
            }
        } catch (const StoreError &e) {
            // SQLite can report busy without waiting (a lock it cannot queue for), PostgreSQL a
            // lock timeout or serialization failure; retry those until the time budget is spent.
            if (e.kind() != StoreError::Busy || waited.elapsed() >= m_busyTimeoutMs)
                throw;
            std::this_thread::sleep_for(std::chrono::milliseconds(10 * (attempt + 1)));
        }
    }
}

} // namespace failurespot
