// hfnpr glue for POV-Ray's view: the pass that draws npr strokes, outlines, lines and hatching
// once a frame is traced.
//
// Compiled inside POV-Ray's source/backend/scene/view.cpp (patch 0004-npr-strokes.patch).
// Only scenes with strokes, an outline, lines or hatching get a FrameRecord (SceneData::Npr_FramePass); for
// them the view keeps a copy of every traced block, the media record each pixel's levels, and
// after the last block this pass draws the strokes into the copy and sends the changed image to
// the front end again, as ordinary pixel blocks: the front end, the display and every output
// format see strokes like any traced pixel.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <vector>

#include "npr/frame_record.h"
#include "npr/visible_points.h"
#include "volume/atomic_file.h"

namespace pov
{

static void Npr_StartFrame(ViewData& viewData)
{
	viewData.Npr_Frame.reset();
	if(viewData.GetSceneData()->Npr_FramePass)
		viewData.Npr_Frame = std::make_shared<npr::FrameRecord>((int)viewData.GetWidth(), (int)viewData.GetHeight());
}

// A finished block of final (one-pixel) size, kept for the pass.
static void Npr_StorePixels(ViewData& viewData, const POVRect& rect, const vector<Colour>& pixels, unsigned int size)
{
	if(!viewData.Npr_Frame || size != 1 || pixels.size() != rect.GetArea())
		return;
	std::vector<float> rgbft;
	rgbft.reserve(pixels.size() * 5);
	for(vector<Colour>::const_iterator i(pixels.begin()); i != pixels.end(); i++)
	{
		rgbft.push_back(i->red());
		rgbft.push_back(i->green());
		rgbft.push_back(i->blue());
		rgbft.push_back(i->filter());
		rgbft.push_back(i->transm());
	}
	viewData.Npr_Frame->storePixels(rect.left, rect.top, rect.right, rect.bottom, &rgbft[0]);
}

// tools/coherence: with the environment variable HFNPR_VISIBLE_POINTS naming a file, the frame's
// visible surface points and its camera (npr/visible_points.h) are written there, for scenes
// whose styles keep surfaces (lines, hatching). A failure is reported and does not stop the render.
static void Npr_WriteVisiblePoints(ViewData& viewData)
{
	const char *path = std::getenv("HFNPR_VISIBLE_POINTS");
	if(path == NULL || !viewData.Npr_Frame)
		return;
	npr::VisiblePoints v;
	v.points = viewData.Npr_Frame->visiblePoints();
	const Camera& c = viewData.GetCamera();
	if(v.points.empty() || (c.Type != PERSPECTIVE_CAMERA && c.Type != ORTHOGRAPHIC_CAMERA))
		return;
	v.width = viewData.Npr_Frame->width();
	v.height = viewData.Npr_Frame->height();
	v.camera.kind = c.Type == ORTHOGRAPHIC_CAMERA ? npr::Camera::Kind::Orthographic : npr::Camera::Kind::Perspective;
	v.camera.location = npr::Vec3{c.Location[X], c.Location[Y], c.Location[Z]};
	v.camera.direction = npr::Vec3{c.Direction[X], c.Direction[Y], c.Direction[Z]};
	v.camera.right = npr::Vec3{c.Right[X], c.Right[Y], c.Right[Z]};
	v.camera.up = npr::Vec3{c.Up[X], c.Up[Y], c.Up[Z]};
	try
	{
		vol::write_text_file(path, npr::formatVisiblePoints(v));
	}
	catch(const std::exception& e)
	{
		std::fprintf(stderr, "hfnpr: HFNPR_VISIBLE_POINTS: %s\n", e.what());
	}
}

// After all blocks: strokes, then the rows they changed sent again in strips. Pen and ink use
// as many threads as the render (+WT); the picture does not depend on it. With the environment
// variable HFNPR_STATS set, the pass prints its time on stderr (benchmarks).
static void Npr_FramePass(ViewData& viewData, int renderThreads, TaskQueue&)
{
	if(!viewData.Npr_Frame)
		return;
	const std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
	const std::clock_t cpuStart = std::clock(); // the process's CPU time: the pass's threads, once tracing is done
	const bool drew = viewData.Npr_Frame->applyPass(renderThreads);
	if(std::getenv("HFNPR_STATS") != NULL)
		std::fprintf(stderr, "hfnpr: stroke pass %.3f ms (%.3f ms CPU)\n",
		             std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count(),
		             1000.0 * double(std::clock() - cpuStart) / CLOCKS_PER_SEC);
	Npr_WriteVisiblePoints(viewData);
	if(!drew)
		return;
	const npr::FrameRecord& frame = *viewData.Npr_Frame;
	const POVRect& area = viewData.GetRenderArea();
	const int first = max((int)area.top, frame.changedTop()), last = min((int)area.bottom, frame.changedBottom());
	const int strip = 32;
	for(int top = first; frame.changedTop() >= 0 && top <= last; top += strip)
	{
		const int bottom = min(top + strip - 1, last);
		vector<POVMSFloat> pixelvector;
		pixelvector.reserve(size_t(bottom - top + 1) * (area.right - area.left + 1) * 5);
		for(int y = top; y <= bottom; y++)
			for(int x = (int)area.left; x <= (int)area.right; x++)
				for(int c = 0; c < 5; c++)
					pixelvector.push_back(frame.pixels()[(size_t(y) * frame.width() + x) * 5 + c]);

		POVMS_Message pixelblockmsg(kPOVObjectClass_PixelData, kPOVMsgClass_ViewImage, kPOVMsgIdent_PixelBlockSet);
		POVMS_Attribute pixelattr(pixelvector);
		pixelblockmsg.Set(kPOVAttrib_PixelBlock, pixelattr);
		pixelblockmsg.SetInt(kPOVAttrib_PixelSize, 1);
		pixelblockmsg.SetInt(kPOVAttrib_Left, area.left);
		pixelblockmsg.SetInt(kPOVAttrib_Top, top);
		pixelblockmsg.SetInt(kPOVAttrib_Right, area.right);
		pixelblockmsg.SetInt(kPOVAttrib_Bottom, bottom);
		pixelblockmsg.SetInt(kPOVAttrib_ViewId, viewData.GetViewId());
		pixelblockmsg.SetSourceAddress(viewData.GetSceneData()->backendAddress);
		pixelblockmsg.SetDestinationAddress(viewData.GetSceneData()->frontendAddress);
		POVMS_SendMessage(pixelblockmsg);
	}
}

}
