// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOpenImageIONetworkSource
 * @brief   reads an image through OpenImageIO on the client and hands it to the render server
 *
 * The source of the plugin's OpenImageIOTexture proxy: ParaView's
 * vtkNetworkImageSource (the source of its ImageTexture) with
 * vtkOpenImageIOReader in place of that class's fixed reader list (bmp, jpg,
 * png, ppm, tif, hdr). UpdateImage (the proxy's post_push) reads FileName on
 * the client, sends the image to the render server's root when there is a
 * separate one, and broadcasts it to every rank of a parallel run, so the file
 * only needs to exist where the client runs (where the GUI's file dialog and
 * Python look). The output is that image, unchanged (vtkOpenImageIOReader's
 * data: the file's channels, unsigned char or float, row 0 at the bottom).
 * A missing or unreadable file is the reader's error (the file named, with
 * OpenImageIO's message) and gives an empty image.
 *
 * @sa vtkOpenImageIOReader vtkTexture
 */
#ifndef vtkOpenImageIONetworkSource_h
#define vtkOpenImageIONetworkSource_h

#include "LocalIlluminationParaViewIOModule.h" // for export macro
#include "vtkImageAlgorithm.h"
#include "vtkNew.h" // for the buffer

class vtkImageData;

class LOCALILLUMINATIONPARAVIEWIO_EXPORT vtkOpenImageIONetworkSource : public vtkImageAlgorithm
{
public:
  static vtkOpenImageIONetworkSource* New();
  vtkTypeMacro(vtkOpenImageIONetworkSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The image file, read on the client. Default: none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * Reads the file (client) or receives the image (render server), when
   * FileName changed since the last call. The proxy calls it after pushing
   * its properties.
   */
  void UpdateImage();

protected:
  vtkOpenImageIONetworkSource();
  ~vtkOpenImageIONetworkSource() override;

  int RequestInformation(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkOpenImageIONetworkSource(const vtkOpenImageIONetworkSource&) = delete;
  void operator=(const vtkOpenImageIONetworkSource&) = delete;

  char* FileName = nullptr;
  vtkNew<vtkImageData> Buffer;
  vtkTimeStamp UpdateImageTime;
};

#endif
