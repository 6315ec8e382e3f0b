// exosuit-workbench: the desktop workbench.
#include <QApplication>
#include <QMainWindow>

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QMainWindow w;
  w.setWindowTitle("Exosuit Workbench");
  w.resize(1280, 800);
  w.show();
  return QApplication::exec();
}
