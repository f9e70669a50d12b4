/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | efaDemFoam: CFD-DEM of the Erosion Function
   \\    /   O peration     | Apparatus, built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of efaDemFoam, distributed under the terms of the GNU
    General Public License version 3 or later (see LICENSE), as OpenFOAM.

Class
    Foam::demCloud

    (Over 500 lines: the interface the solver, the coupling, the function
    objects, the utilities and the tests use, with its Usage table.)

Group
    grpDemCloud

Description
    A lightweight DEM cloud of spheres: contiguous structure-of-arrays
    storage, linked-cell contact search with a Verlet skin, velocity Verlet
    integration at a fixed DEM step, analytic and triangulated walls, the
    contact laws of micpCohesion, erosion bookkeeping, and OpenFOAM
    Lagrangian I/O (lagrangian/demCloud: an OpenFOAM Cloud<passiveParticle>
    in 'coordinates' geometry, as foamToVTK and ParaView read it, with the
    per-grain fields and the exact restart data; see demCloudIO.C).

    Contact search: neighbourList (linked cells, Verlet skin, the pair
    lists ordered by id so that a restart reproduces an uninterrupted run
    bitwise). Integration: verletIntegrator (velocity Verlet, implicit
    drag). Time step: timeStepCheck (Rayleigh, Hertz and bond limits).
    Removal: grainRemoval. Per-grain storage: demGrains (grainStorage,
    one field registry).

    Coupling interface (for efaDemFoam; all per-particle arrays are in
    storage order, i = 0 .. size()-1, and change order only when grains are
    removed, which only evolve() does):
    - read: size(), position(), velocity(), omega(), diameter(),
      density(), mass(), frozen(), origId(), time()
    - set once per CFD step: fluidVelocity() [m/s], fluidDragCoeff()
      K_i [kg/s] (drag K_i (U_f - v_i) with the current v_i at every
      substep, semi-implicit), fluidForce() [N] (pressure gradient,
      viscous, buoyancy; constant over the CFD step). Sized by size();
      they are reset to zero after removal of grains.
    - evolve(nSubSteps): first removes the grains that have left the DEM
      domain (removal criteria; the coupling arrays are compacted with the
      storage, so size() may drop), then does nSubSteps DEM steps.
      fluidImpulse()[i] is then the impulse [N s] the fluid gave grain i
      during those steps (the sum of (K_i (U_f - v_i) + F_f,i) dt/2 over
      the half kicks), indexed like the storage after evolve, so the fluid
      receives exactly minus it. Reset at the next evolve. Set the fluid
      arrays after evolve (or after a size() change) for the next call.
    - freeze(true): the grains do not move, evolve only advances the clock
      (the paper's first 1 s); freeze(false) releases them.
    - counters: nContacts(), nWallContacts(), nRemoved(), removedMass().

Usage
    constant/demCloudProperties:
    \verbatim
    timeStep            1e-6;       // DEM step [s]
    forceTimeStep       false;
    gravity             (0 0 -9.81);
    skin                1e-4;       // Verlet skin [m]
    particleMaterial    sand;
    characteristicVelocity 0.5;     // for the Hertz time report [m/s]
    overlapTolerance    0.01;       // initial overlap / d allowed (table)
    maxInitialOverlap   0.05;       // overlap / d allowed at a coupled start
    allowGrainsOutsideDomain false; // accept grains removed at once
    contactModel        hertzMindlin;
    cohesionModel       sjkr;
    rollingResistanceModel none;
    contactBlocks       true;       // the law several contacts at a time
    contactSimd         auto;       // auto | sse2 | avx2 (same results)
    grainOrder          none;       // none | spatial (sorted at the start)
    materials { sand {...} wall {...} }
    walls { ... }                   // see demWalls
    prescribedMotion { ids (0); velocity (0 0 1e-3); }   // optional
    removal
    {
        bounds      (1.2 0 -0.02) (1.4 0.05 0.05);
        origin      (1.3 0.025 0);  // optional downstream criterion
        direction   (1 0 0);
        distance    0.02;
    }
    initialParticles "constant/specimen.dat";   // if no cloud at start time
    \endverbatim

    \table
        Property         | Description                          | Required | Default
        timeStep         | DEM step [s]                         | yes |
        forceTimeStep    | accept a step above the Rayleigh step | no  | false
        gravity          | [m/s^2]                              | no  | (0 0 -9.81)
        skin             | Verlet skin [m], >= 0                | no  | 0.1 d_min
        characteristicVelocity | for the Hertz time [m/s], > 0  | no  | 1
        particleMaterial | material of the grains               | no  | sand
        overlapTolerance | allowed overlap/d of initialParticles | no  | 0.01
        maxInitialOverlap | allowed overlap/d at a coupled start | no  | 0.05
        allowGrainsOutsideDomain | accept grains outside the domain at a coupled start | no | false
        removal          | removal criteria                     | no  | none
        initialParticles | x y z d [rho] table                  | no  |
        density          | grain density if not in the table, > 0 | no  | 2650
        prescribedMotion | grains moved, not integrated (see prescribedMotion) | no |
        decomposition    | replicated (every processor every grain) or decomposed (demDecomposition: DEM only) | no | replicated
        decompositionDirection | axis of the slabs of a decomposed cloud | no | x
        haloWidth        | halo of a decomposed cloud [m]       | no | d_max + skin
        contactBlocks    | the grain-grain law several contacts at a time (hertzMindlin + history + sjkr, none or cementedBond, no rolling; the same numbers) | no | true
        grainOrder       | none (the grains in the order read) or spatial (sorted once at the start along a Z-order curve of cells d_max + skin, demIds renumbered, origId kept; the force sums in another order: round-off; demCloudOrder.C) | no | none
        contactSimd      | the blocks' lanes and the half kicks (with and without fluid): auto (avx2 where the processor has AVX2, else sse2), sse2 (2 contacts at a time, the scalar kick), avx2 (4 contacts, 4 grains at a time); the same doubles | no | auto
    \endtable

    Decomposed (demCloudDecomposed.C, demDecomposition): each processor
    integrates the grains of its slab, with ghosts of its neighbours'
    grains within the halo; bit for bit the serial run
    (tests/cases/decomposedDem). Not yet with the fluid coupling,
    prescribedMotion, addParticle or removeFlagged (FatalError).

    Bonds (cementedBond, parallelBond): cement() bonds the touching pairs
    once; an intact bonded pair stays in the neighbour list whatever its
    distance (a parallel bond holds across a gap); bonds broken are
    counted (nBrokenBonds(), logged by evolve). With parallelBond the time
    step is also checked against the bonds: per grain the sum of the
    squared angular frequencies of its bonds (each normal, shear,
    twisting and bending mode alone, parallelBond::bondFrequencySqr),
    omega_max^2 its maximum; FatalIOError above the velocity-Verlet
    stability limit 2/omega_max unless forceTimeStep, a warning below 20
    steps per bond period 2 pi/omega_max.

    The parts of the cloud are classes of their own: demGrains (the
    per-grain storage, one field registry, grainStorage), neighbourList
    (linked cells + Verlet skin), verletIntegrator (the half kick),
    grainRemoval (removal criteria, postProcessing/<name>Removal) and
    timeStepCheck (Rayleigh, Hertz, bond limits).

SourceFiles
    demCloud.C
    demCloudForces.C
    demCloudIO.C
    demCloudRead.C
    demCloudOpenFOAMCloud.C
    demCloudDiagnostics.C
    demCloudStartChecks.C
    demCloudBonds.C
    demCloudDecomposed.C
    demCloudOrder.C

\*---------------------------------------------------------------------------*/

#ifndef demCloud_H
#define demCloud_H

#include "IOdictionary.H"
#include "regIOobject.H"
#include "DynamicList.H"
#include "vectorField.H"
#include "contactLaw.H"
#include "contactHistory.H"
#include "hertzHistoryBlock.H"
#include "demWalls.H"
#include "prescribedMotion.H"
#include "demGrains.H"
#include "neighbourList.H"
#include "grainRemoval.H"
#include "timeStepCheck.H"
#include "demDecomposition.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;
class polyMesh;

/*---------------------------------------------------------------------------*\
                          Class demCloud Declaration
\*---------------------------------------------------------------------------*/

class demCloud
:
    public regIOobject,
    protected demGrains
{
public:

    // Public Data Types

        //- A particle pair of the neighbour list with the hot part of its
        //  history (the rest: neighbourList's cold store, pairHistory)
        typedef neighbourList::pairEntry pairEntry;

        //- A particle pair with its whole history
        typedef neighbourList::pairHistory pairHistory;

        //- A particle-wall element pair with its history
        typedef neighbourList::wallEntry wallEntry;


private:

    // Private Data

        //- The time
        const Time& time_;

        //- The CFD mesh (may be null: DEM-only without mesh)
        const polyMesh* meshPtr_;

        //- Cloud name
        const word name_;

        //- The settings, constant/demCloudProperties
        IOdictionary dict_;

        //- The contact law: materials, pair table, selected models
        contactLaw law_;

        //- DEM step [s]
        scalar deltaT_;

        //- Gravity [m/s^2]
        vector g_;

        //- Verlet skin [m]
        scalar skin_;

        //- The time-step check (Rayleigh, Hertz, bonds)
        timeStepCheck timeStep_;

        //- Material index of new grains
        label particleMaterial_;

        //- Walls
        demWalls walls_;

        //- DEM clock [s] and step counter
        scalar demTime_;
        label stepIndex_;

        //- All grains frozen (coupling spin-up)
        bool frozenAll_;


        // Particle storage: the fields of demGrains (x_, v_, ...)

            //- Next unused id
            label nextId_;


        // Coupling arrays

            vectorField fluidVelocity_;
            scalarField fluidDragCoeff_;
            vectorField fluidForce_;
            vectorField fluidImpulse_;


        // Contact search

            //- The neighbour lists
            neighbourList neighbours_;

            //- Its grain pairs and grain-wall pairs
            DynamicList<pairEntry>& pairs_;
            DynamicList<wallEntry>& wallPairs_;

            //- Are the forces those of the current state?
            bool forcesValid_;

            //- The constants of a grain pair of the list, aligned with
            //  pairs_ (made once per list build, demCloudForces.C)
            struct pairConstants
            {
                //- Grains i, j as offsets into the grain arrays'
                //  doubles: 3 i, 3 j (x_[i] at x_.cdata()->cdata() + oI)
                label oI, oJ;
                //- Radii R_i, R_j, R_i + R_j and the effective radius R*
                //  [m] (consecutive: the block loop loads the four at
                //  once)
                scalar RI, RJ, RSum, Rstar;
                //- Effective mass m* (a frozen partner has infinite
                //  mass) [kg]
                scalar mstar;
                //- The contact test's (0.5 (d_i + d_j))^2 [m^2]
                scalar cutSqr;
                //- The material pair's coefficients
                const contactPairCoefficients* coeffs;
            };

            //- The constants of a grain-wall pair, aligned with wallPairs_
            struct wallConstants
            {
                label i;
                scalar R;
                const contactPairCoefficients* coeffs;
            };

            DynamicList<pairConstants> pairConst_;
            DynamicList<wallConstants> wallConst_;

            //- Are pairConst_, wallConst_ those of the lists?
            bool pairConstValid_;

            //- The grain-grain law in blocks where the law allows it
            //  (hertzHistoryBlockLanes)
            bool contactBlocks_;

            //- The lanes of the blocks: SSE2 (2 contacts) or AVX2 (4)
            enum class simdType { sse2, avx2 };

            //- contactSimd: auto (avx2 where the processor has it), sse2,
            //  avx2 (the blocks and the half kicks); the same
            //  doubles either way
            simdType contactSimd_;


        // Removal

            grainRemoval removal_;
            label initialCount_;


        // Diagnostics

            label nContacts_;
            label nWallContacts_;


        // Bonds and prescribed motion (issue 15)

            //- Bonds broken since the start (of this run or restart)
            label nBrokenBonds_;

            //- Grains moved at a given velocity (optional)
            autoPtr<prescribedMotion> motion_;

            //- Apply the prescribed motion's velocities, frozen flags
            //  (once); returns the storage indices of its grains
            labelList applyPrescribedMotion();

            //- Write / read the parallel-bond forces (restart data,
            //  demCloudBonds.C)
            void writeBondState(const word& instance) const;
            void readBondState(const word& instance);

        // The decomposed cloud (demCloudDecomposed.C)

            //- decomposition decomposed (else replicated)
            bool decomposedMode_ = false;

            //- The slabs, the halo and its exchange (decomposed only)
            autoPtr<demDecomposition> decomp_;

            //- Grains owned here: [0, nOwned_), the ghosts after them
            label nOwned_ = 0;

            //- Global counters of the last evolve (decomposed)
            label nContactsGlobal_ = 0;
            label nWallContactsGlobal_ = 0;
            label nBrokenBondsGlobal_ = 0;

            //- Read the 'decomposition' switch (FatalIOError on a bad word)
            void readDecompositionSwitch();

            //- Make the decomposition (every processor holds every grain)
            void setupDecomposition();

            //- Migrate, send the halo and build the lists (initial: every
            //  processor holds every grain and keeps its own)
            void redistribute(const bool initial);

        // The grain order (demCloudOrder.C)

            //- grainOrder spatial (else none)
            bool spatialOrder_ = false;

            //- The storage is in spatial order (sorted here, or read from
            //  a state that says so: demCloudState spatialOrder)
            bool ordered_ = false;

            //- Read the 'grainOrder' setting (FatalIOError on a bad word)
            void readGrainOrder();

            //- The storage indices along a Z-order curve of the linked
            //  cells (d_max + skin), ties in storage order
            labelList spatialOrder() const;

            //- Sort the grains in space once (grainOrder spatial, not yet
            //  ordered), renumber the demIds, carry the histories over
            void orderGrains();

        // Read and start checks (demCloudIO.C)

            //- Set by the coupling: the state is written as that of a
            //  coupled run
            bool coupled_ = false;

            //- The cloud read was written by a coupled run (a restart:
            //  checkCoupledStart does not check its grains again)
            bool readCoupled_ = false;


    // Private Member Functions

        //- Entry key of dict (deflt if absent), FatalIOError naming the
        //  entry, its value, the range and the file unless >= minVal
        //  (> minVal if strict)
        static scalar checkedEntry
        (
            const dictionary& dict,
            const word& key,
            const scalar deflt,
            const scalar minVal,
            const bool strict,
            const char* what
        );

        //- Append a particle (storage only)
        void append
        (
            const label id,
            const label origId,
            const vector& x,
            const scalar d,
            const scalar rho
        );

        //- Resize the coupling arrays to size(), zeroed
        void resizeCoupling();

        //- Rebuild the neighbour lists, carrying the history over
        void buildLists();

        //- Has any particle moved more than skin/2 since the last build?
        bool needRebuild() const;

        //- Contact and gravity forces (and torques) at the current state
        void computeForces(const scalar historyDeltaT);

        //- Make pairConst_, wallConst_ for the current lists
        void makePairConstants();

        //- The force loops with one composed kernel
        template<class Kernel>
        void forceLoops(const Kernel& kernel, const scalar historyDeltaT);

        //- The grain-grain and grain-wall loops (every kernel call
        //  inlined; the grain-grain law in blocks where contactBlocks)
        template<class Kernel>
        void contactLoops(const Kernel& kernel, const scalar historyDeltaT);

        //- Grain-grain pair k by the composed kernel; nc: contacts counted
        template<class Kernel>
        inline void pairContact
        (
            const Kernel& kernel,
            const scalar historyDeltaT,
            const label k,
            label& nc
        );

        //- The grain-grain pairs, the law Width contacts at a time
        template<int Width, class Kernel>
        inline void contactBlockLoop
        (
            const Kernel& kernel,
            const scalar historyDeltaT,
            label& nc
        );

        #if defined(HERTZHISTORYBLOCK_AVX2)
        //- contactBlockLoop<4> compiled for AVX2 (called only where the
        //  processor has it)
        template<class Kernel>
        HERTZHISTORYBLOCK_TARGET_AVX2
        void contactBlocksAvx2
        (
            const Kernel& kernel,
            const scalar historyDeltaT,
            label& nc
        );
        #endif

        //- Read contactSimd (auto, sse2, avx2)
        static simdType readContactSimd(const dictionary& dict);

        //- Remove grains by the removal criteria; log
        void removeParticles();

        //- Compact the storage keeping the particles flagged true (and
        //  the halo lists of a decomposed cloud)
        void compact(const UList<bool>& keep);

        //- Read the cloud from the time folder; false if absent
        bool readCloud(const word& instance);

        //- Write the v1706 'positions' file ('(x y z) celli') of the
        //  given points into <instance>/lagrangian/<name>
        void writePositions
        (
            const word& instance,
            const UList<point>& points,
            const labelUList& cells
        ) const;

        //- The grains this processor writes (storage indices: all in
        //  serial; in parallel those whose centre is in this processor's
        //  mesh and in no lower processor's, those in no mesh on the
        //  master) and the cell of this processor's mesh holding each
        //  grain (-1: none)
        labelList ownedGrains(labelList& cells) const;

        //- Write the grains sel as an OpenFOAM Cloud<passiveParticle>
        //  (needs the mesh; cellOf from ownedGrains): 'coordinates'
        //  (barycentric, celli tetFacei tetPti), 'positions' if
        //  particle::writeLagrangianPositions, the field 'inMesh' and
        //  uniform/lagrangian/<name>/cloudProperties
        void writeOpenFOAMCloud
        (
            const word& instance,
            const labelUList& sel,
            const labelUList& cellOf
        ) const;

        //- The contact history of a cloud written decomposed: every
        //  processor's files (parallel: gathered; serial: processor0 ..
        //  nWriters-1's files), sorted by the pair ids, one entry per pair
        //  (demCloudRead.C)
        void gatherDecomposedHistory
        (
            const word& instance,
            const label nWriters,
            List<label>& pairIds,
            List<vector>& shear,
            List<vector>& rolling,
            List<scalar>& chi,
            List<label>& bonds,
            List<label>& wallIds,
            List<vector>& wallShear,
            List<vector>& wallRolling,
            List<scalar>& wallChi,
            List<label>& wallBonds
        ) const;

        //- Read particles from the initialParticles table
        void readInitialParticles(const fileName& file);

        //- Check initial overlaps
        void checkOverlaps() const;


public:

    //- Runtime type information
    ClassName("demCloud");


    // Constructors

        //- Construct from the time, an optional mesh, reading
        //  constant/<name>Properties, and the cloud at the current time (if
        //  written) or the initialParticles table
        demCloud
        (
            const Time& runTime,
            const polyMesh* meshPtr,
            const word& cloudName = "demCloud"
        );

        //- Construct from a given dictionary (tests, preparation)
        demCloud
        (
            const Time& runTime,
            const polyMesh* meshPtr,
            const dictionary& dict,
            const word& cloudName = "demCloud"
        );

        //- No copy construct
        demCloud(const demCloud&) = delete;

        //- No copy assignment
        void operator=(const demCloud&) = delete;


    // Member Functions

        // Access

            //- Number of grains
            label size() const
            {
                return x_.size();
            }

            //- Number of grains owned here (size() less the ghosts of a
            //  decomposed cloud; the storage indices [0, nOwned()))
            label nOwned() const
            {
                return decomp_.valid() ? nOwned_ : x_.size();
            }

            //- Is the cloud decomposed (decomposition decomposed)?
            bool decomposed() const { return decomp_.valid(); }

            //- The decomposition (a decomposed cloud only)
            const demDecomposition& decomposition() const { return *decomp_; }

            const UList<vector>& position() const { return x_; }
            const UList<vector>& velocity() const { return v_; }
            const UList<vector>& omega() const { return omega_; }
            const UList<scalar>& diameter() const { return d_; }
            const UList<scalar>& density() const { return rho_; }
            const UList<scalar>& mass() const { return mass_; }
            const UList<bool>& frozen() const { return frozen_; }
            const UList<label>& origId() const { return origId_; }
            const UList<label>& id() const { return id_; }

            //- The per-grain storage
            const demGrains& grains() const { return *this; }

            //- Contact force + gravity of the last step [N]
            const UList<vector>& force() const { return f_; }

            //- DEM step [s]
            scalar deltaT() const { return deltaT_; }

            //- DEM clock [s]
            scalar time() const { return demTime_; }

            //- DEM steps done
            label stepIndex() const { return stepIndex_; }

            //- The settings
            const dictionary& dict() const { return dict_; }

            //- The walls
            demWalls& walls() { return walls_; }
            const demWalls& walls() const { return walls_; }

            //- The materials
            const contactMaterials& materials() const
            {
                return law_.materials();
            }

            //- The contact law
            const contactLaw& law() const { return law_; }

            //- Gravity
            const vector& gravity() const { return g_; }

            //- Skin
            scalar skin() const { return skin_; }

            //- The pair list (tests, diagnostics)
            const UList<pairEntry>& pairs() const { return pairs_; }

            //- The whole history of a pair of the list
            contactHistory pairHistoryOf(const pairEntry& p) const
            {
                return neighbours_.history(p);
            }


        // Coupling

            vectorField& fluidVelocity() { return fluidVelocity_; }
            scalarField& fluidDragCoeff() { return fluidDragCoeff_; }
            vectorField& fluidForce() { return fluidForce_; }
            const vectorField& fluidImpulse() const { return fluidImpulse_; }

            //- Freeze (true) or release all grains
            void freeze(const bool f) { frozenAll_ = f; }

            //- Are the grains frozen?
            bool frozenAll() const { return frozenAll_; }

            //- Advance by nSubSteps DEM steps
            void evolve(const label nSubSteps);

            //- Number of particle-particle contacts (last step)
            label nContacts() const
            {
                return decomp_.valid() ? nContactsGlobal_ : nContacts_;
            }

            //- Number of particle-wall contacts (last step)
            label nWallContacts() const
            {
                return
                    decomp_.valid() ? nWallContactsGlobal_ : nWallContacts_;
            }

            //- Grains removed since the start (of this run or restart)
            label nRemoved() const { return removal_.nRemoved(); }

            //- Mass of the removed grains [kg]
            scalar removedMass() const { return removal_.removedMass(); }

            //- Grains in the cloud at the start plus those added since
            label initialCount() const { return initialCount_; }

            //- Neighbour list rebuilds so far
            label nRebuilds() const { return neighbours_.nRebuilds(); }

            //- Intact bonds now
            label nBonds() const;

            //- Bonds broken since the start (of this run or restart)
            label nBrokenBonds() const
            {
                return decomp_.valid() ? nBrokenBondsGlobal_ : nBrokenBonds_;
            }

            //- The prescribed motion (null if none)
            const prescribedMotion* motion() const { return motion_.get(); }


        // Edit

            //- Add a grain at rest; returns its index
            label addParticle
            (
                const vector& x,
                const scalar d,
                const scalar rho
            );

            //- Set the velocity of grain i
            void setVelocity(const label i, const vector& U) { v_[i] = U; }

            //- Set the angular velocity of grain i
            void setOmega(const label i, const vector& w) { omega_[i] = w; }

            //- Freeze or release grain i
            void setFrozen(const label i, const bool f);

            //- Remove the grains flagged true (preparation); no logging
            void removeFlagged(const UList<bool>& flag);

            //- Apply the bonding cohesion model (cementedBond,
            //  parallelBond) to the pairs touching now (no-op for other
            //  cohesion models); returns the bonds made
            label cement();

            //- Check the time step against the Rayleigh/Hertz times of the
            //  grains now in the cloud (FatalIOError, see Description)
            void checkTimeStep() const;

            //- Check initial overlaps now (FatalIOError on excess)
            void checkInitialOverlaps() const { checkOverlaps(); }

            //- The checks of a coupled start (demCloudIO.C; not repeated
            //  at the restart of a coupled run): FatalIOError if the cloud
            //  has no grain, if a grain is outside the domain (outside the
            //  removal box or beyond the removal distance, i.e. removed and
            //  counted as eroded at the first step; a grain outside the
            //  CFD mesh is not a fault: the EFA tube is below it) unless
            //  'allowGrainsOutsideDomain true', or if two grains overlap by
            //  more than 'maxInitialOverlap' (default 0.05) of the smaller
            //  diameter
            void checkCoupledStart() const;

            //- The coupling drives this cloud: written as a coupled run
            void markCoupled() { coupled_ = true; }

            //- Set the DEM clock (e.g. to the CFD start time)
            void setTime(const scalar t) { demTime_ = t; }

            //- Set gravity
            void setGravity(const vector& g) { g_ = g; }


        // Diagnostics

            //- Mean coordination number of the non-frozen grains counting
            //  grain contacts only (and the total including walls)
            scalar coordinationNumber(const bool withWalls = false) const;

            //- Total kinetic energy [J]
            scalar kineticEnergy() const;


        // I/O

            //- Write the cloud into time folder 'instance' (default: the
            //  current time of time_)
            void write(const word& instance = word::null) const;

            //- The cloud is registered on the Time (so that function
            //  objects find it by name) but writes itself through write()
            virtual bool writeData(Ostream&) const
            {
                return true;
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
