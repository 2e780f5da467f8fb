// hfnpr glue for POV-Ray's media: the density-threshold cartoon method (thesis section 4.3).
//
// Compiled inside POV-Ray's source/backend/interior/media.cpp, which includes this file
// (patch 0003-npr-threshold.patch); the only place where npr's crossing finder meets
// POV-Ray's Media, Ray and density pigments.
//
// A media with an npr block does no emission, absorption or scattering integration and no
// light sampling: its colour along a ray is the colour of the deepest threshold level the ray
// reaches, composited over what lies behind. Only a lit block (lit_levels.ipp) looks at one
// light, at one point per ray. Media without npr blocks never get here beyond
// one pointer test per media in ComputeMedia.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "backend/math/matrices.h"
#include "backend/pattern/warps.h"

#include "npr/density_gradient.h"
#include "npr/density_lipschitz.h"
#include "npr/frame_record.h"
#include "npr/interval_crossings.h"
#include "npr/level_blend.h"
#include "npr/local_maximum.h"
#include "npr/lit_tones.h"
#include "npr/media_style.h"
#include "npr/pixel_footprint.h"
#include "npr/threshold_crossings.h"
#include "npr/vdb_crossing_finder.h"
#include "npr/povray/hyperfun_pattern.h"

namespace pov
{

// How one media's rays meet its density: either an exact search in a density file's voxels
// (rays mapped into the file's unit cube by the density's transformations), an exact search on a
// hyperfun pattern's function (rays mapped into model space), or sampling with refinement of
// POV-Ray's own density evaluation (any other density).
class NprMediaBinding
{
	public:
		// The exact path applies when the density is a single density_file pattern whose value
		// is the file's density itself: no density map but the default black-to-white one, ramp
		// wave, frequency 0 (or 1 with phase 0 and no sample above 1), and only transformations
		// among its warps.
		NprMediaBinding(const Media& media)
		{
			const PIGMENT *density = media.Density;
			if(density != NULL && density->Next == NULL && density->Type == DENSITY_FILE_PATTERN &&
			   Npr_IsIdentityMap(density->Blend_Map) && density->Wave_Type == RAMP_WAVE &&
			   density->Vals.Density_File != NULL && density->Vals.Density_File->Data != NULL &&
			   Npr_OnlyTransforms(density->Warps))
			{
				if(Npr_BindVdb(*density)) // density_file vdb: its grid (no npr::Volume below)
					warps = density->Warps;
				std::shared_ptr<const npr::Volume> volume = Npr_VolumeOf(density->Vals.Density_File->Data);
				const bool identityWave = volume && (density->Frequency == 0.0 ||
				                          (density->Frequency == 1.0 && density->Phase == 0.0 && Npr_MaxSample(*volume) <= 1.0));
				if(identityWave)
				{
					finder.reset(new npr::VolumeCrossingFinder(volume,
					             npr::interpolationFromPovray(density->Vals.Density_File->Interpolation)));
					gradient.reset(new npr::VolumeGradient(volume, finder->interpolation()));
					warps = density->Warps;
					// smooth edges: how far apart two pixels' densities can be (one pass over the samples)
					if(media.Npr_Style && media.Npr_Style->threshold && media.Npr_Style->threshold->edges == npr::EdgeMode::Smooth)
					{
						lipschitz = npr::lipschitzBound(*volume, finder->interpolation());
						const npr::Vec3 zero = CubePoint(npr::Vec3{0, 0, 0}); // the map is affine
						for(int a = 0; a < 3; a++)
							cubeAxes[a] = CubePoint(npr::Vec3{a == 0 ? 1.0 : 0.0, a == 1 ? 1.0 : 0.0, a == 2 ? 1.0 : 0.0}) - zero;
					}
					for(const WARP *w = warps; w != NULL; w = w->Next_Warp)
						if(w->Warp_Type == TRANSFORM_WARP)
							transformsLastFirst.insert(transformsLastFirst.begin(), &(reinterpret_cast<const TRANS *>(w)->Trans));
				}
			}
			// The same conditions for a hyperfun pattern, whose values never exceed 1.
			if(density != NULL && density->Next == NULL && density->Type == HYPERFUN_PATTERN &&
			   density->Vals.Npr_Hyperfun != NULL && Npr_IsIdentityMap(density->Blend_Map) &&
			   density->Wave_Type == RAMP_WAVE && Npr_OnlyTransforms(density->Warps) &&
			   (density->Frequency == 0.0 || (density->Frequency == 1.0 && density->Phase == 0.0)))
			{
				const Npr_Hyperfun_Pattern& pattern = *density->Vals.Npr_Hyperfun;
				hyperfun = pattern.field;
				hyperfunSearch = pattern.search;
				hyperfunGrid = pattern.Grid(); // built now, at parse time, once per pattern
				warps = density->Warps;
			}
			this->density = density;
			if(std::getenv("HFNPR_STATS") != NULL)
				std::fprintf(stderr, "hfnpr: npr media density: %s\n", finder ? "density file, exact voxel search" :
				             vdbFinder ? "vdb grid, exact voxel search" :
				             hyperfun ? "hyperfun function, interval root isolation" : "general density, sampling with refinement");
		}

		npr::CrossingResult Find(const npr::MediaStyle& style, const Ray& ray, DBL depth, const npr::CrossingOptions& options,
		                         TraceThreadData *td) const
		{
			return FindLevels(ray, 0.0, depth, &style.thresholds[0], (int)style.thresholds.size(), options, td);
		}

		// The largest spread of the density between a pixel and its neighbours (npr/level_blend.h)
		// anywhere on the ray's segment [0, depth], from the density file's Lipschitz bound
		// (npr/density_lipschitz.h) and the neighbours' offsets in the file's unit cube; infinite
		// when unknown. The offsets are affine in the depth, so the bound, a sum of the absolute
		// values of their components, is convex in it: its larger end bounds the whole segment.
		double SpreadBound(const Ray& ray, DBL depth, TraceThreadData *td) const
		{
			const double unknown = npr::kUnboundedSpread;
			if(!lipschitz || !td->Npr_FootprintValid || !std::isfinite(depth))
				return unknown;
			const npr::Ray r{npr::Vec3{ray.Origin[X], ray.Origin[Y], ray.Origin[Z]},
			                 npr::Vec3{ray.Direction[X], ray.Direction[Y], ray.Direction[Z]}};
			const std::optional<std::array<npr::PixelOffsets, 2> > ends = npr::offsetsAtEnds(td->Npr_Footprint, r, 0.0, depth);
			if(!ends)
				return unknown;
			double bound = 0.0;
			for(const npr::PixelOffsets& o : *ends)
				bound = std::max(bound, npr::spreadBound(*lipschitz, CubeOffset(o.right), CubeOffset(o.below)));
			return std::isfinite(bound) ? bound : unknown;
		}

		// The largest density within `voxels` voxels of depth t along the ray, from a few samples
		// (npr/local_maximum.h; a density file or grid only, else `found` itself). A voxel is the
		// finest axis's in the file's unit cube, the shortest edge of a grid's voxels.
		npr::CrossingResult MaxNear(const Ray& ray, DBL depth, double voxels, const npr::CrossingResult& found) const
		{
			if(!finder && !vdbFinder)
				return found;
			const npr::Ray r = CubeRay(ray);
			const double length = std::sqrt(r.direction.x * r.direction.x + r.direction.y * r.direction.y + r.direction.z * r.direction.z);
			if(!(length > 0.0))
				return found;
			struct Voxels : npr::DensityFunction
			{
				const npr::VolumeCrossingFinder *finder;
				const npr::VdbCrossingFinder *vdbFinder;
				double operator()(const npr::Vec3& p) const
				{
					return finder ? finder->density(p) : vdbFinder->volume().density(vdbFinder->interpolation(), p);
				}
			} density;
			density.finder = finder.get();
			density.vdbFinder = vdbFinder.get();
			double h; // `voxels` voxels as a step of the ray parameter
			if(finder)
			{
				const npr::Volume& v = finder->volume();
				const double cells = std::max(v.nx(), std::max(v.ny(), v.nz()));
				h = voxels / (cells * length);
			}
			else
				h = voxels * vdbFinder->volume().voxelSize() / length;
			const npr::LocalMaximum m = npr::maximumNear(density, r, found.maxDepth, found.maxDensity, h, 0.0, depth);
			npr::CrossingResult out = found;
			out.maxDensity = m.density;
			out.maxDepth = m.depth;
			return out;
		}

		// The largest density along the ray's segment [t0, t1] (auto thresholds, method view), to
		// 1e-5: finer than the view histogram needs, and it lets the search skip most blocks.
		double MaxDensity(const Ray& ray, DBL t0, DBL t1, TraceThreadData *td) const
		{
			const double above = std::numeric_limits<double>::max();
			npr::CrossingOptions exact;
			exact.exactMaxDensity = true;
			exact.maxTolerance = 1e-5;
			return FindLevels(ray, t0, t1, &above, 1, exact, td).maxDensity;
		}

		// The density at a point of the scene, as the rays see it.
		double Density(const npr::Vec3& p, TraceThreadData *td) const
		{
			if(finder)
				return finder->density(CubePoint(p));
			return NprPigmentDensity(density, td)(p);
		}

		// The crossings of `count` thresholds on the ray's segment [t0, t1].
		npr::CrossingResult FindLevels(const Ray& ray, DBL t0, DBL t1, const double *thresholds, int count,
		                               const npr::CrossingOptions& options, TraceThreadData *td) const
		{
			if(vdbFinder) // the ray in the grid's world space, through the density's transformations
				return vdbFinder->find(CubeRay(ray), t0, t1, thresholds, count, options);
			if(finder)
				return finder->find(CubeRay(ray), t0, t1, thresholds, count, options);
			if(hyperfun && options.method == npr::CrossingMethod::Exact)
			{
				npr::IntervalCrossingOptions search = hyperfunSearch;
				search.depthTolerance = options.tolerance;
				search.reachTolerance = options.reachTolerance;
				return npr::findIntervalCrossings(hyperfun->thread_density(), hyperfunGrid, CubeRay(ray), t0, t1,
				                                  thresholds, count, search);
			}
			NprPigmentDensity f(density, td);
			npr::Ray r;
			r.origin = npr::Vec3{ray.Origin[X], ray.Origin[Y], ray.Origin[Z]};
			r.direction = npr::Vec3{ray.Direction[X], ray.Direction[Y], ray.Direction[Z]};
			return npr::findFunctionCrossings(f, r, t0, t1, thresholds, count, options);
		}

		// The density's gradient at world point p (lit levels, npr/density_gradient.h): a density
		// file's exactly, from its interpolant in the unit cube, brought back to world space by the
		// transposed inverse of each transformation (last first); any other density by central
		// differences of step h.
		Vector3d Gradient(const Vector3d& p, DBL h, TraceThreadData *td) const
		{
			if(finder)
			{
				VECTOR u;
				Assign_Vector(u, *p);
				Npr_Warp(u, warps);
				const npr::Vec3 g = (*gradient)(npr::Vec3{u[X], u[Y], u[Z]});
				VECTOR n = {g.x, g.y, g.z};
				for(std::vector<const TRANSFORM *>::const_iterator t(transformsLastFirst.begin()); t != transformsLastFirst.end(); t++)
					MTransNormal(n, n, *t);
				return Vector3d(n[X], n[Y], n[Z]);
			}
			NprPigmentDensity f(density, td);
			const npr::Vec3 g = npr::CentralDifferenceGradient(f, h)(npr::Vec3{p[X], p[Y], p[Z]});
			return Vector3d(g.x, g.y, g.z);
		}

		// How far a ray along `direction` (world) must go to leave a level surface it starts on:
		// half a voxel of a density file (the largest of its axes' steps), else `otherwise`.
		DBL SurfaceOffset(const Vector3d& direction, DBL otherwise) const
		{
			if(!finder)
				return otherwise;
			VECTOR o = {0.0, 0.0, 0.0}, e;
			Assign_Vector(e, *direction);
			Npr_Warp(o, warps);
			Npr_Warp(e, warps);
			const npr::Volume& v = finder->volume();
			const DBL cells = max(fabs(e[X] - o[X]) * v.nx(), max(fabs(e[Y] - o[Y]) * v.ny(), fabs(e[Z] - o[Z]) * v.nz()));
			return cells > 0.0 ? 0.5 / cells : otherwise;
		}

		// The density file's samples when rays search them exactly, else NULL.
		const npr::Volume *Voxels() const { return finder ? &finder->volume() : NULL; }

		bool IsExact() const { return finder || vdbFinder; }

	private:
		// A point of the scene in the file's unit cube (or a hyperfun model's space), through the
		// density's transformations.
		npr::Vec3 CubePoint(const npr::Vec3& p) const
		{
			VECTOR q;
			Make_Vector(q, p.x, p.y, p.z);
			Npr_Warp(q, warps);
			return npr::Vec3{q[X], q[Y], q[Z]};
		}

		// The difference of two points in the file's unit cube, from theirs in the scene: the
		// warps' linear parts, as a matrix (cubeAxes: the images of the scene's axes).
		npr::Vec3 CubeOffset(const npr::Vec3& v) const
		{
			return v.x * cubeAxes[0] + v.y * cubeAxes[1] + v.z * cubeAxes[2];
		}

		// The ray in the same space; the map is affine, so the ray parameter t is the same on both
		// sides.
		npr::Ray CubeRay(const Ray& ray) const
		{
			const npr::Vec3 o{ray.Origin[X], ray.Origin[Y], ray.Origin[Z]};
			const npr::Vec3 d{ray.Direction[X], ray.Direction[Y], ray.Direction[Z]};
			npr::Ray r;
			r.origin = CubePoint(o);
			r.direction = CubePoint(o + d) - r.origin;
			return r;
		}

		std::unique_ptr<npr::VolumeCrossingFinder> finder;
		std::unique_ptr<npr::VdbCrossingFinder> vdbFinder;
		std::unique_ptr<npr::VolumeGradient> gradient; // with the finder: its interpolant's gradient
		std::optional<npr::Vec3> lipschitz;             // with the finder, for smooth edges (if bounded)
		npr::Vec3 cubeAxes[3];                          // with lipschitz: CubeOffset's images of x, y and z
		std::shared_ptr<const hfvox::ModelDensityField> hyperfun; // a hyperfun pattern's model
		npr::IntervalCrossingOptions hyperfunSearch;
		const npr::DensityBoundGrid *hyperfunGrid = NULL;        // owned by the model
		const WARP *warps = NULL;
		std::vector<const TRANSFORM *> transformsLastFirst; // the warps' transformations, for normals
		const PIGMENT *density = NULL;

		// POV-Ray's density at a point, as media sees it (the product of the media's density
		// pigments); its grey value (mean of red, green, blue) is compared with the thresholds.
		class NprPigmentDensity : public npr::DensityFunction
		{
			public:
				NprPigmentDensity(const PIGMENT *d, TraceThreadData *t) : density(d), td(t) {}
				double operator()(const npr::Vec3& p) const
				{
					if(density == NULL)
						return 1.0; // a media without density has density 1 everywhere
					RGBColour c;
					Evaluate_Density_Pigment(density, Vector3d(p.x, p.y, p.z), c, td);
					return (c.red() + c.green() + c.blue()) / 3.0;
				}
			private:
				const PIGMENT *density;
				TraceThreadData *td;
		};

		// No map, or POV-Ray's default grey map (0 -> black, 1 -> white): grey value = density.
		static bool Npr_IsIdentityMap(const BLEND_MAP *map)
		{
			if(map == NULL)
				return true;
			if(map->Number_Of_Entries != 2 || map->Type != COLOUR_TYPE)
				return false;
			const BLEND_MAP_ENTRY& a = map->Blend_Map_Entries[0];
			const BLEND_MAP_ENTRY& b = map->Blend_Map_Entries[1];
			for(int c = 0; c < 5; c++)
				if(a.Vals.colour[c] != 0.0f || b.Vals.colour[c] != (c < 3 ? 1.0f : 0.0f))
					return false;
			return a.value == 0.0f && b.value == 1.0f;
		}

		// A density_file vdb whose wave gives the grid's density itself (as for DF3 files above)
		// gets the exact search in its grid.
		bool Npr_BindVdb(const PIGMENT& density)
		{
			const std::shared_ptr<const npr::VdbVolume> *vdb = density.Vals.Density_File->Data->Npr_Vdb;
			if(vdb == NULL || !(density.Frequency == 0.0 || (density.Frequency == 1.0 && density.Phase == 0.0 && (*vdb)->maxValue() <= 1.0)))
				return false;
			vdbFinder.reset(new npr::VdbCrossingFinder(*vdb, npr::interpolationFromPovray(density.Vals.Density_File->Interpolation)));
			return true;
		}

		static bool Npr_OnlyTransforms(const WARP *warp)
		{
			for(; warp != NULL; warp = warp->Next_Warp)
				if(warp->Warp_Type != TRANSFORM_WARP && warp->Warp_Type != NO_WARP)
					return false;
			return true;
		}

		// What Warp_EPoint does for a chain of transformations.
		static void Npr_Warp(VECTOR p, const WARP *warp)
		{
			for(; warp != NULL; warp = warp->Next_Warp)
				if(warp->Warp_Type == TRANSFORM_WARP)
					MInvTransPoint(p, p, &(reinterpret_cast<const TRANS *>(warp)->Trans));
		}

		static double Npr_MaxSample(const npr::Volume& v)
		{
			double m = 0.0;
			for(size_t n = 0; n < v.sampleCount(); n++)
				m = std::max(m, v.density(n));
			return m;
		}

		// The samples of a density file as an npr::Volume: an extended file's own volume, or
		// for a stock file a copy of its samples (made once, kept with the file's data).
		static std::shared_ptr<const npr::Volume> Npr_VolumeOf(DENSITY_FILE_DATA *data)
		{
			if(data->Npr_Volume == NULL)
			{
				npr::Df3Format format;
				format.kind = npr::Df3Kind::Stock;
				format.type = data->Type == 4 ? npr::SampleType::UInt32 :
				              data->Type == 2 ? npr::SampleType::UInt16 : npr::SampleType::UInt8;
				if((data->Type != 1 && data->Type != 2 && data->Type != 4) || data->Sx == 0 || data->Sy == 0 || data->Sz == 0)
					return std::shared_ptr<const npr::Volume>();
				npr::Volume *v = new npr::Volume(int(data->Sx), int(data->Sy), int(data->Sz), format);
				const size_t n = v->sampleCount();
				for(size_t i = 0; i < n; i++)
					v->setRaw(i, data->Type == 4 ? data->Density32[i] : data->Type == 2 ? data->Density16[i] : data->Density8[i]);
				data->Npr_Volume = v;
			}
			// The file's data owns the volume and outlives every media that uses it.
			return std::shared_ptr<const npr::Volume>(data->Npr_Volume, [](const npr::Volume*) {});
		}
};

// After parsing and transformations: an npr media simulates nothing else, and binds its rays
// to its density.
static void Npr_PostProcess(Media& media)
{
	if(!media.Npr_Style)
		return;
	media.use_absorption = false;
	media.use_emission = false;
	media.use_scattering = false;
	media.use_extinction = false;
	media.Npr_Binding = std::make_shared<const NprMediaBinding>(media);
}

static inline bool Npr_AnyNprMedia(const MediaVector& medias)
{
	for(MediaVector::const_iterator i(medias.begin()); i != medias.end(); i++)
		if((*i)->Npr_Style)
			return true;
	return false;
}

static void Npr_RecordBackground(TraceThreadData& td, const npr::MediaStyle& style, const Colour& behind)
{
	const float rgbft[5] = {behind.red(), behind.green(), behind.blue(), behind.filter(), behind.transm()};
	td.Npr_Frame->recordBackground(&style, td.Npr_PixelX, td.Npr_PixelY, rgbft);
}

#include "npr/povray/lit_levels.ipp" // lit { } tones and cartoon shadows

// How fast the density changes from this pixel to the next around the ray's maximum density:
// from the maximum to the neighbouring pixels' camera rays at its depth (false for rays that
// are not the camera ray continued, and without a maximum).
static bool Npr_PixelSlope(const NprMediaBinding& binding, const Ray& ray, const npr::CrossingResult& found,
                           npr::PixelSlope& slope, TraceThreadData *td)
{
	if(!td->Npr_FootprintValid || !(found.maxDensity > 0.0) || !std::isfinite(found.maxDepth))
		return false;
	const npr::Ray r{npr::Vec3{ray.Origin[X], ray.Origin[Y], ray.Origin[Z]},
	                 npr::Vec3{ray.Direction[X], ray.Direction[Y], ray.Direction[Z]}};
	const npr::Vec3 p = r.at(found.maxDepth);
	const std::optional<npr::PixelOffsets> o = npr::offsetsAt(td->Npr_Footprint, r, p);
	if(!o)
		return false;
	slope.dx = binding.Density(p + o->right, td) - found.maxDensity;
	slope.dy = binding.Density(p + o->below, td) - found.maxDensity;
	return true;
}

// npr_threshold's smooth edges and gradual levels (level_blend.h): the ray's colour mixes the
// level colours over `colour` by the share of the pixel each covers, from the ray's maximum
// density and, for smooth edges, its slope to the neighbouring pixels. The search found the
// maximum exactly within `window` (CrossingOptions::maxWindow) of each threshold, of which
// `smoothWindow` is the smooth edges' part, `spreadBound` or less:
//   - with a bounded spread (spreadBound <= smoothWindow), a maximum outside every window gives
//     each level a share of 0 or 1: the step, as with edges hard, without measuring the slope;
//   - else, where the slope spreads the pixel wider than smoothWindow and the maximum lies
//     outside the window, the maximum is refined within one and a half voxels of the highest
//     density found (not searched again along the whole ray: an estimate, for the steepest
//     borders only).
// Rays that are not the camera ray continued keep a hard border.
static void Npr_BlendLevels(const NprMediaBinding& binding, const npr::MediaStyle& style, const Ray& ray, DBL depth,
                            npr::CrossingResult found, double window, double spreadBound, Colour& colour, TraceThreadData *td)
{
	const npr::ThresholdStyle& levels = *style.threshold;
	const double smoothWindow = style.smoothWindow(spreadBound);
	bool exact = false; // the maximum is within a window: found exactly
	for(size_t k = 0; k < style.thresholds.size(); k++)
		exact = exact || std::fabs(found.maxDensity - style.thresholds[k]) <= window;
	const bool step = !exact && spreadBound <= smoothWindow;
	npr::PixelSlope slope;
	bool sloped = !step && levels.edges == npr::EdgeMode::Smooth && Npr_PixelSlope(binding, ray, found, slope, td);
	if(sloped)
	{
		const double spread = 0.5 * (std::fabs(slope.dx) + std::fabs(slope.dy));
		if(spread > smoothWindow && !exact)
		{
			found = binding.MaxNear(ray, depth, 1.5, found);
			sloped = Npr_PixelSlope(binding, ray, found, slope, td);
		}
	}
	npr::Rgbft behind;
	behind.red = colour.red(); behind.green = colour.green(); behind.blue = colour.blue();
	behind.filter = colour.filter(); behind.transmit = colour.transm();
	npr::Rgbft out;
	if(step || (!sloped && levels.gradual == 0.0))
	{
		const int level = style.thresholdLevel(found.level); // a step, as with edges hard
		if(level == 0)
			return;
		out = npr::compositeOver(npr::thresholdLevelColour(levels, level), behind);
	}
	else
	{
		const int n = (int)levels.entries.size();
		double thresholds[npr::kMaxThresholdLevels];
		for(int k = 0; k < n; k++)
			thresholds[k] = levels.entries[k].threshold;
		const npr::LevelWeights w = npr::levelWeights(found.maxDensity, sloped ? &slope : NULL, thresholds, n, levels.gradual);
		if(w.weight[0] == 1.0)
			return;
		out = npr::blendLevels(w, levels, behind);
	}
	colour = Colour(out.red, out.green, out.blue, out.filter, out.transmit);
}

// The npr media of `medias` along the ray's segment [0, isect.Depth]: each composites the
// colour of the deepest level its ray reaches over `colour` (what lies behind; a lit level's
// tone at its first crossing), and a pixel's centre ray records its levels when the frame has
// a stroke pass. Shadow rays pass npr media untouched unless a shadow level blocks them
// (Npr_ShadowRay: lit points' own shadows, npr_casts_shadow).
static void Npr_ComputeMedia(const MediaVector& medias, const Ray& ray, const Intersection& isect,
                             Colour& colour, TraceThreadData *td, Trace *trace, Trace::TraceTicket& ticket)
{
	if(ray.IsShadowTestRay())
	{
		Npr_ShadowRay(medias, ray, isect, colour, td);
		return;
	}
	for(MediaVector::const_iterator i(medias.begin()); i != medias.end(); i++)
	{
		const Media& media = **i;
		if(!media.Npr_Style || !media.Npr_Binding)
			continue;
		const npr::MediaStyle& style = *media.Npr_Style;
		if(style.thresholds.empty())
			continue; // an auto block left without thresholds (the parser refuses that)
		// Blended levels want the maximum exactly near each threshold, within the widest spread
		// this ray's pixels can have.
		const double spreadBound = style.blendsLevels() ? media.Npr_Binding->SpreadBound(ray, isect.Depth, td) : npr::kUnboundedSpread;
		const npr::CrossingOptions options = style.blendCrossing(spreadBound);
		const npr::CrossingResult found = media.Npr_Binding->Find(style, ray, isect.Depth, options, td);
		// The centre ray of a pixel leaves its levels for the frame pass (strokes).
		if(found.level > 0 && td->Npr_RecordPixel && td->Npr_Frame != NULL)
			td->Npr_Frame->record(&style, td->Npr_PixelX, td->Npr_PixelY, found);
		// ... and, for strokes of `colour auto`, the colour behind the media (no extra ray).
		if(td->Npr_RecordPixel && td->Npr_Frame != NULL && style.strokesNeedBackground())
			Npr_RecordBackground(*td, style, colour);
		const int level = style.threshold ? style.thresholdLevel(found.level) : 0;
		if(style.blendsLevels())
			Npr_BlendLevels(*media.Npr_Binding, style, ray, isect.Depth, found, options.maxWindow, spreadBound, colour, td);
		else if(level > 0)
		{
			npr::Rgbft behind;
			behind.red = colour.red(); behind.green = colour.green(); behind.blue = colour.blue();
			behind.filter = colour.filter(); behind.transmit = colour.transm();
			const npr::Rgbft shown = !npr::needsLight(*style.threshold) ? npr::thresholdLevelColour(*style.threshold, level) :
				Npr_LitLevelColour(media, *style.threshold, level, ray, found.firstCrossing[npr::mergedLevelOf(style, level) - 1],
				                   isect.Depth, td, trace, ticket);
			const npr::Rgbft out = npr::compositeOver(shown, behind);
			colour = Colour(out.red, out.green, out.blue, out.filter, out.transmit);
		}
	}
}

}
