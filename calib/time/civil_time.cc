#include "calib/time/civil_time.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace boresight {
namespace {

// Floor division and the matching non-negative remainder.
std::int64_t FloorDiv(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
  return q;
}

void CheckField(bool ok, const char* field, std::int64_t value) {
  if (!ok) {
    throw std::invalid_argument(std::string("civil time: ") + field + " = " +
                                std::to_string(value) + " is out of range");
  }
}

}  // namespace

bool IsLeapYear(int year) { return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0; }

int DaysInMonth(int year, int month) {
  CheckField(month >= 1 && month <= 12, "month", month);
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return (month == 2 && IsLeapYear(year)) ? 29 : kDays[month - 1];
}

// The calendar is counted in 400-year eras (146'097 days each) of years that start on 1 March,
// so that the leap day is the last day of a year and the month lengths before it are fixed.
std::int64_t DaysFromCivil(const CivilDate& date) {
  CheckField(date.year >= -1'000'000 && date.year <= 1'000'000, "year", date.year);
  CheckField(date.month >= 1 && date.month <= 12, "month", date.month);
  CheckField(date.day >= 1 && date.day <= DaysInMonth(date.year, date.month), "day", date.day);
  const std::int64_t year_from_march = date.year - (date.month <= 2 ? 1 : 0);
  const std::int64_t era = FloorDiv(year_from_march, 400);
  const std::int64_t year_of_era = year_from_march - era * 400;                      // 0..399
  const std::int64_t month_from_march = (date.month + 9) % 12;                       // March = 0
  const std::int64_t day_of_year = (153 * month_from_march + 2) / 5 + date.day - 1;  // 0..365
  const std::int64_t day_of_era =
      year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;  // 0..146'096
  // 719'468 days from 0000-03-01 to 1970-01-01.
  return era * 146'097 + day_of_era - 719'468;
}

CivilDate CivilFromDays(std::int64_t days) {
  const std::int64_t shifted = days + 719'468;
  const std::int64_t era = FloorDiv(shifted, 146'097);
  const std::int64_t day_of_era = shifted - era * 146'097;  // 0..146'096
  const std::int64_t year_of_era =
      (day_of_era - day_of_era / 1'460 + day_of_era / 36'524 - day_of_era / 146'096) / 365;
  const std::int64_t day_of_year =
      day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
  const std::int64_t month_from_march = (5 * day_of_year + 2) / 153;  // 0..11
  CivilDate date;
  date.day = static_cast<int>(day_of_year - (153 * month_from_march + 2) / 5 + 1);
  date.month =
      static_cast<int>(month_from_march < 10 ? month_from_march + 3 : month_from_march - 9);
  date.year = static_cast<int>(year_of_era + era * 400 + (date.month <= 2 ? 1 : 0));
  return date;
}

std::int64_t NsFromCivil(const CivilDateTime& time) {
  CheckField(time.hour >= 0 && time.hour <= 23, "hour", time.hour);
  CheckField(time.minute >= 0 && time.minute <= 59, "minute", time.minute);
  CheckField(time.second >= 0 && time.second <= 59, "second", time.second);
  CheckField(time.nanosecond >= 0 && time.nanosecond < kNsPerSecond, "nanosecond", time.nanosecond);
  const std::int64_t days = DaysFromCivil({time.year, time.month, time.day});
  // int64 nanoseconds cover +-106'751 days around 1970.
  constexpr std::int64_t kMaxDays =
      std::numeric_limits<std::int64_t>::max() / kNsPerSecond / kSecondsPerDay - 1;
  CheckField(days >= -kMaxDays && days <= kMaxDays, "year", time.year);
  const std::int64_t seconds =
      days * kSecondsPerDay + time.hour * 3600 + time.minute * 60 + time.second;
  return seconds * kNsPerSecond + time.nanosecond;
}

CivilDateTime CivilFromNs(std::int64_t t_ns) {
  const std::int64_t seconds = FloorDiv(t_ns, kNsPerSecond);
  const std::int64_t days = FloorDiv(seconds, kSecondsPerDay);
  const std::int64_t second_of_day = seconds - days * kSecondsPerDay;
  const CivilDate date = CivilFromDays(days);
  CivilDateTime time;
  time.year = date.year;
  time.month = date.month;
  time.day = date.day;
  time.hour = static_cast<int>(second_of_day / 3600);
  time.minute = static_cast<int>((second_of_day % 3600) / 60);
  time.second = static_cast<int>(second_of_day % 60);
  time.nanosecond = t_ns - seconds * kNsPerSecond;
  return time;
}

}  // namespace boresight
