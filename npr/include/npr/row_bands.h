// Splitting a frame pass's rows among threads: [first, last) cut into at most `threads`
// contiguous bands of nearly equal size, each given to one thread. A pass that writes only its
// own band's pixels, from inputs nobody writes meanwhile, computes every pixel exactly as a
// single thread would: the picture does not depend on the thread count.
#ifndef NPR_ROW_BANDS_H
#define NPR_ROW_BANDS_H

#include <functional>

namespace npr {

// How many bands forEachRowBand makes of `rows` rows: min(threads, rows), at least 1 (threads
// < 1 counts as 1), 0 for no rows. No band is empty.
int rowBandCount(int rows, int threads);

// Calls band(index, begin, end) once for each band (index 0.. from the top), the first on the
// calling thread and the others on threads of their own, and returns when all are done. An
// exception thrown by a band is rethrown here once every band has finished (the lowest index's,
// when several throw). Where no more threads can be started, the calling thread runs the rest.
void forEachRowBand(int first, int last, int threads, const std::function<void(int index, int begin, int end)>& band);

}  // namespace npr

#endif
