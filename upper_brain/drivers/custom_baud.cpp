// Non-standard baud rates (the RM48 link's 223 400 baud, errata 63 and 121) through Linux's
// termios2 / BOTHER. In its own file: <asm/termbits.h> cannot be included beside <termios.h>.
#include <asm/termbits.h>
#include <sys/ioctl.h>

namespace bluefoot::upper {

bool set_custom_baud(int fd, int baud) {
  struct termios2 t;
  if (ioctl(fd, TCGETS2, &t) != 0) {
    return false;
  }
  t.c_cflag &= ~static_cast<tcflag_t>(CBAUD);
  t.c_cflag |= BOTHER;
  t.c_ispeed = static_cast<speed_t>(baud);
  t.c_ospeed = static_cast<speed_t>(baud);
  return ioctl(fd, TCSETS2, &t) == 0;
}

}  // namespace bluefoot::upper
