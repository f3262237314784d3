#include "headless/offscreen_window.h"

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkPointData.h>
#include <vtkWindowToImageFilter.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace bedlab::headless {

int glx_shims_anchor();  // glx_shims.cpp

OffscreenWindow::OffscreenWindow(int width, int height) : ctx_(width, height) {
  (void)glx_shims_anchor();
  win_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  win_->SetOwnContext(false);
  win_->SetSize(width, height);
  win_->SetReadyForRendering(true);
  win_->SetMapped(1);
  win_->SetIsDirect(1);
  win_->SetSupportsOpenGL(1);
  win_->SetFrameBlitModeToNoBlit();
  win_->SetMultiSamples(0);
  win_->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &OffscreenWindow::on_make_current);
  win_->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &OffscreenWindow::on_query);
  win_->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, this, &OffscreenWindow::on_query);
  win_->AddObserver(vtkCommand::WindowIsDirectEvent, this, &OffscreenWindow::on_query);
}

OffscreenWindow::~OffscreenWindow() {
  ctx_.make_current();
  win_->Finalize();
}

void OffscreenWindow::on_make_current(vtkObject*, unsigned long, void*) { ctx_.make_current(); }

void OffscreenWindow::on_query(vtkObject*, unsigned long event, void* data) {
  if (!data) return;
  if (event == vtkCommand::WindowIsCurrentEvent) *static_cast<bool*>(data) = ctx_.is_current();
  else *static_cast<int*>(data) = 1;
}

void OffscreenWindow::resize(int width, int height) {
  if (width == ctx_.width() && height == ctx_.height()) return;
  ctx_.resize(width, height);
  win_->SetSize(width, height);
}

void OffscreenWindow::render() {
  ctx_.make_current();
  win_->Render();
}

std::vector<unsigned char> OffscreenWindow::read_rgb() {
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win_);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  vtkImageData* img = grab->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  auto* px = static_cast<unsigned char*>(img->GetScalarPointer());
  std::vector<unsigned char> out(std::size_t(dims[0]) * dims[1] * 3);
  const std::size_t row = std::size_t(dims[0]) * 3;
  for (int y = 0; y < dims[1]; ++y)  // VTK images are bottom row first
    std::memcpy(out.data() + std::size_t(y) * row, px + std::size_t(dims[1] - 1 - y) * row, row);
  return out;
}

void OffscreenWindow::write_png(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
    throw std::runtime_error("cannot write " + path + ": no directory " + parent.string());
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win_);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0 || !std::filesystem::exists(path))
    throw std::runtime_error("cannot write PNG " + path);
}

}  // namespace bedlab::headless
