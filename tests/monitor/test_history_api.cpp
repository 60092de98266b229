// The /api/history query: times as ISO-8601 UTC or ns since the epoch, defaults, and a clear
// error for each bad parameter; the reply's JSON.
#include <gtest/gtest.h>

#include "duloc/monitor/history_api.hpp"

namespace duloc::monitor {
namespace {

using Params = std::multimap<std::string, std::string>;

TEST(HistoryApiTest, ReadsIsoUtcAndNanosecondTimes) {
  EXPECT_EQ(parseStamp("1970-01-01T00:00:00Z", "from"), 0);
  EXPECT_EQ(parseStamp("2024-05-01T12:00:00Z", "from"), 1714564800LL * kNsPerSecond);
  EXPECT_EQ(parseStamp("2024-05-01T12:00:00.25Z", "from"), 1714564800LL * kNsPerSecond + 250000000);
  EXPECT_EQ(parseStamp("2000-02-29T23:59:59.000000001Z", "to"), 951868799LL * kNsPerSecond + 1);
  EXPECT_EQ(parseStamp("1714564800000000000", "to"), 1714564800LL * kNsPerSecond);
}

TEST(HistoryApiTest, RejectsBadTimesNamingTheParameter) {
  for (const char* bad : {"yesterday", "2024-05-01 12:00:00", "2024-13-01T00:00:00Z",
                          "2024-05-01T12:00:00+02:00", "-5", "99999999999999999999"}) {
    try {
      parseStamp(bad, "from");
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind("from: ", 0), 0u) << e.what();
    }
  }
}

TEST(HistoryApiTest, DefaultsToEverythingUntilNowWithTheDefaultLimit) {
  const auto q = parseHistoryQuery({{"vehicle", "IGV07"}}, 1234);
  EXPECT_EQ(q.vehicle_id, "IGV07");
  EXPECT_EQ(q.from_ns, 0);
  EXPECT_EQ(q.to_ns, 1234);
  EXPECT_EQ(q.limit, kHistoryDefaultLimit);
  EXPECT_EQ(parseHistoryQuery({{"vehicle", "IGV07"}, {"limit", "5"}}, 1).limit, 5u);
}

TEST(HistoryApiTest, RejectsBadQueries) {
  for (const Params& bad :
       {Params{}, Params{{"vehicle", ""}}, Params{{"vehicle", "IGV01"}, {"from", "9"}, {"to", "1"}},
        Params{{"vehicle", "IGV01"}, {"limit", "0"}}, Params{{"vehicle", "IGV01"}, {"limit", "x"}},
        Params{{"vehicle", "IGV01"}, {"limit", "100001"}}, Params{{"vehicle", "IGV01"}, {"x", "1"}},
        Params{{"vehicle", "IGV01"}, {"vehicle", "IGV02"}}}) {
    EXPECT_THROW(parseHistoryQuery(bad, 10), std::invalid_argument);
  }
}

TEST(HistoryApiTest, TheReplyCarriesEventsAlertsAndTheTrackInMilliseconds) {
  HistoryQuery q{"IGV02", 1'000'000, 9'000'000, 10};
  VehicleHistory h;
  h.events.push_back({2'000'000, "IGV02", FleetEventKind::kOffline, "no pose"});
  PoseSample p;
  p.at_ns = 3'000'000;
  p.x_m = 4.0;
  h.poses.push_back(p);
  Alert a;
  a.alert_id = "OFFLINE/IGV02";
  a.kind = AlertKind::kOffline;
  a.raised_ns = 2'000'000;
  h.alerts.push_back(a);
  const auto j = historyJson(q, h);
  EXPECT_EQ(j["vehicle_id"], "IGV02");
  EXPECT_EQ(j["from_ms"], 1);
  EXPECT_EQ(j["to_ms"], 9);
  EXPECT_EQ(j["events"][0]["kind"], "OFFLINE");
  EXPECT_EQ(j["events"][0]["t_ms"], 2);
  EXPECT_EQ(j["alerts"][0]["alert_id"], "OFFLINE/IGV02");
  EXPECT_EQ(j["track"]["t_ms"][0], 3);
  EXPECT_EQ(j["track"]["x_m"][0], 4.0);
  EXPECT_EQ(j["truncated"], false);
}

}  // namespace
}  // namespace duloc::monitor
